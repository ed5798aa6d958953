// tests/cli/thumbnail_test.cpp — model files straight from the command line, through the real binary:
// --view / --azimuth / --elevation framing, --transparent PNGs, --samples, --camera-from-file (glTF
// perspective and orthographic cameras) and --max-seconds, and one clear line with exit code 2 for
// each way of getting them wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scene/model_writers.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/scene/primitives.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;
using shadelab::Image;
using shadelab::test::expect_clean_failure;
using shadelab::test::quote;
using shadelab::test::run_shadelab;

// A box 4 wide (x), 1 tall (y) and 2 deep (z), centred on the origin.
fs::path write_box_obj(const fs::path& dir) {
  const fs::path p = dir / "box.obj";
  std::ofstream(p) << "v -2 -0.5 -1\nv 2 -0.5 -1\nv 2 0.5 -1\nv -2 0.5 -1\n"
                      "v -2 -0.5 1\nv 2 -0.5 1\nv 2 0.5 1\nv -2 0.5 1\n"
                      "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 5 8\nf 1 8 4\n"
                      "f 2 3 7\nf 2 7 6\nf 4 8 7\nf 4 7 3\nf 1 2 6\nf 1 6 5\n";
  return p;
}

// The covered pixels (alpha > ½): how many columns and rows hold any, and their centre.
struct Coverage {
  int columns = 0, rows = 0;
  double centre_x = 0, centre_y = 0;
  int zero = 0, one = 0, fractional = 0;
};

Coverage coverage_of(const Image& image) {
  Coverage c;
  int min_x = image.width, max_x = -1, min_y = image.height, max_y = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float a = image.alpha[image.index(x, y)];
      c.zero += a == 0.0f;
      c.one += a == 1.0f;
      c.fractional += a > 0.0f && a < 1.0f;
      if (a > 0.5f) {
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
      }
    }
  if (max_x < 0) return c;
  c.columns = max_x - min_x + 1;
  c.rows = max_y - min_y + 1;
  c.centre_x = 0.5 * (min_x + max_x + 1);
  c.centre_y = 0.5 * (min_y + max_y + 1);
  return c;
}

// Renders with `flags` into a transparent 64 × 48 PNG and reads it back.
Image render_png(const fs::path& model, const std::string& flags, const fs::path& out) {
  const auto r = run_shadelab("render " + quote(model.string()) + " -q --width 64 --height 48 --transparent " + flags +
                              " -o " + quote(out.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  Image image = shadelab::read_image(out.string());
  EXPECT_TRUE(image.has_alpha());
  if (!image.has_alpha()) image.alpha.assign(image.pixels.size(), 0.0f);
  return image;
}

TEST(Thumbnail, TransparentPngHasAlphaWhereTheModelIs) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path box = write_box_obj(dir), out = dir / "box.png";
  const Image image = render_png(box, "--samples 16", out);
  // Colour type 6 (RGBA) in the IHDR chunk.
  std::ifstream in(out, std::ios::binary);
  std::string header(26, '\0');
  in.read(header.data(), 26);
  EXPECT_EQ(static_cast<int>(header[25]), 6);
  const Coverage c = coverage_of(image);
  EXPECT_GT(c.zero, 0);
  EXPECT_GT(c.one, 0);
  EXPECT_GT(c.fractional, 0);  // anti-aliased edges
  // Framed: the model fills 90% of the width or the height, centred.
  EXPECT_TRUE(std::abs(c.columns - 0.9 * 64) <= 2.0 || std::abs(c.rows - 0.9 * 48) <= 2.0) << c.columns << "x" << c.rows;
  EXPECT_NEAR(c.centre_x, 32.0, 1.5);
  EXPECT_NEAR(c.centre_y, 24.0, 1.5);
}

TEST(Thumbnail, NamedViewsAndAnglesFrameFromThatSide) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path box = write_box_obj(dir);
  // Orthographic, so the covered extent is exact: 4 × 2 from the top, 4 × 1 from the front, 2 × 1
  // from the right, each scaled so that the tighter axis spans 90% of the picture.
  const Coverage top = coverage_of(render_png(box, "--view top --ortho", dir / "top.png"));
  EXPECT_NEAR(top.columns, 0.9 * 64, 1.5);
  EXPECT_NEAR(top.rows, 0.9 * 64 / 2, 1.5);
  const Coverage front = coverage_of(render_png(box, "--view front --ortho", dir / "front.png"));
  EXPECT_NEAR(front.columns, 0.9 * 64, 1.5);
  EXPECT_NEAR(front.rows, 0.9 * 64 / 4, 1.5);
  const Coverage right = coverage_of(render_png(box, "--azimuth 90 --elevation 0 --ortho", dir / "right.png"));
  EXPECT_NEAR(right.columns, 0.9 * 64, 1.5);
  EXPECT_NEAR(right.rows, 0.9 * 64 / 2, 1.5);
  // Perspective from anywhere: in frame (nothing on the border) and centred.
  for (const char* flags : {"--view top", "--azimuth 90 --elevation 10", "--view iso", "--elevation -60"}) {
    SCOPED_TRACE(flags);
    const Image image = render_png(box, flags, dir / "perspective.png");
    const Coverage c = coverage_of(image);
    for (int x = 0; x < image.width; ++x)
      EXPECT_EQ(image.alpha[image.index(x, 0)] + image.alpha[image.index(x, image.height - 1)], 0.0f);
    EXPECT_NEAR(c.centre_x, 32.0, 1.5);
    EXPECT_NEAR(c.centre_y, 24.0, 1.5);
  }
}

TEST(Thumbnail, BadViewFlagsFailWithOneLine) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path box = write_box_obj(dir), out = dir / "x.png";
  const std::string base = "render " + quote(box.string()) + " -o " + quote(out.string()) + " ";
  expect_clean_failure(run_shadelab(base + "--view x"), "'x' is not a view; expected one of front, back, left");
  expect_clean_failure(run_shadelab(base + "--view front --azimuth 3"), "not both");
  expect_clean_failure(run_shadelab(base + "--elevation 91"), "--elevation");
  expect_clean_failure(run_shadelab(base + "--samples 3"), "3 is not a perfect square");
  expect_clean_failure(run_shadelab(base + "--samples 1024"), "--samples");
  expect_clean_failure(run_shadelab(base + "--width 8000 --samples 16"), "over the budget");
  EXPECT_FALSE(fs::exists(out));
  const fs::path ppm = dir / "x.ppm", pfm = dir / "x.pfm";
  expect_clean_failure(run_shadelab("render " + quote(box.string()) + " --transparent -o " + quote(ppm.string())),
                       "--transparent: needs an output format with alpha");
  expect_clean_failure(run_shadelab("render " + quote(box.string()) + " --transparent -o " + quote(pfm.string())),
                       "--transparent");
  EXPECT_FALSE(fs::exists(ppm));
  EXPECT_FALSE(fs::exists(pfm));
  // A perfect square works, and the views re-frame built-in scenes too.
  EXPECT_EQ(run_shadelab(base + "-q --width 32 --height 24 --samples 4").exit_code, 0);
  EXPECT_EQ(run_shadelab("render spheres -q --width 32 --height 24 --view left -o " + quote(out.string())).exit_code, 0);
}

// The default light rig lights a model seen from any side, straight down and straight up included,
// for a model away from the Y axis (where a rig built on +Y × back used to vanish and go dark).
TEST(Thumbnail, DefaultLightsLightEveryViewOfAnOffCentreModel) {
  const fs::path dir = shadelab::test::output_dir();
  shadelab::Mesh cube = shadelab::make_cube(2.0f);
  for (shadelab::Vec3& p : cube.positions) p += shadelab::Vec3(3.0f, 1.0f, -2.0f);
  const fs::path model = dir / "off_centre_cube.obj";
  shadelab::test::write_file(model, shadelab::test::to_obj(cube));
  const fs::path out = dir / "view.pfm";
  for (const std::string flags :
       {"--view front", "--view back", "--view left", "--view right", "--view top", "--view bottom", "--view iso",
        "--elevation 90", "--elevation -90", "--azimuth 120 --elevation 90", "--azimuth -45 --elevation -90",
        "--view top --ortho", "--view top --backend ray"}) {
    SCOPED_TRACE(flags);
    const auto r = run_shadelab("render " + quote(model.string()) + " -q --width 33 --height 33 --ambient 0 0 0 " +
                                flags + " -o " + quote(out.string()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Image image = shadelab::read_image(out.string());
    for (const shadelab::Vec3& c : image.pixels) ASSERT_TRUE(std::isfinite(c.x + c.y + c.z));
    // The picture's centre is the middle of the face turned to the camera: lit by the key light.
    const shadelab::Vec3 centre = image.at(16, 16);
    EXPECT_GT(std::max({centre.x, centre.y, centre.z}), 0.1f) << centre.x << " " << centre.y << " " << centre.z;
  }
}

// A box 1 along x, 2 along y and 3 along z, as a binary STL (or OBJ) file.
fs::path write_box_1_2_3(const fs::path& dir, const std::string& name) {
  shadelab::Mesh box = shadelab::make_cube(1.0f);
  for (shadelab::Vec3& p : box.positions) p *= shadelab::Vec3(1.0f, 2.0f, 3.0f);
  const fs::path p = dir / name;
  shadelab::test::write_file(p, name.ends_with(".stl") ? shadelab::test::to_stl_binary(box) : shadelab::test::to_obj(box));
  return p;
}

// Seen from the front through an orthographic camera, the model's width over its height in pixels.
double front_aspect(const fs::path& model, const std::string& flags, const fs::path& out) {
  const Coverage c = coverage_of(render_png(model, "--view front --ortho " + flags, out));
  return c.rows > 0 ? double(c.columns) / c.rows : 0.0;
}

TEST(Thumbnail, UpAxisOfAModelFile) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path stl = write_box_1_2_3(dir, "box.stl"), obj = write_box_1_2_3(dir, "box.obj");
  // An STL file is +Z up: from the front, the box is 1 wide and 3 (its z) tall; --up y keeps the
  // file's +Y up (1 × 2). Any other format is +Y up unless --up z says otherwise.
  EXPECT_NEAR(front_aspect(stl, "", dir / "stl.png"), 1.0 / 3.0, 0.05);
  EXPECT_NEAR(front_aspect(stl, "--up z", dir / "stl_z.png"), 1.0 / 3.0, 0.05);
  EXPECT_NEAR(front_aspect(stl, "--up y", dir / "stl_y.png"), 1.0 / 2.0, 0.05);
  EXPECT_NEAR(front_aspect(obj, "", dir / "obj.png"), 1.0 / 2.0, 0.05);
  EXPECT_NEAR(front_aspect(obj, "--up z", dir / "obj_z.png"), 1.0 / 3.0, 0.05);

  const fs::path out = dir / "x.png";
  expect_clean_failure(run_shadelab("render " + quote(stl.string()) + " --up x -o " + quote(out.string())), "--up");
  expect_clean_failure(run_shadelab("render showcase --up z -o " + quote(out.string())), "--up: applies to a model file");
  EXPECT_FALSE(fs::exists(out));
}

// A glTF of the cube primitive with one camera node; `camera_json` is the glTF camera object.
fs::path write_gltf_with_camera(const fs::path& dir, const std::string& name, const std::string& camera_json,
                                const std::string& translation) {
  auto g = shadelab::test::to_gltf(shadelab::make_cube(2.0f), name + ".bin");
  const std::string nodes = R"("scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}])";
  const auto at = g.json.find(nodes);
  EXPECT_NE(at, std::string::npos);
  g.json.replace(at, nodes.size(),
                 R"("scenes": [{"nodes": [0, 1]}], "nodes": [{"mesh": 0}, {"camera": 0, "translation": )" + translation +
                     R"(}], "cameras": [)" + camera_json + "]");
  shadelab::test::write_file(dir / (name + ".bin"), g.bin);
  shadelab::test::write_file(dir / (name + ".gltf"), g.json);
  return dir / (name + ".gltf");
}

TEST(Thumbnail, CameraFromFile) {
  const fs::path dir = shadelab::test::output_dir();
  // A narrow perspective camera 10 in front of the 2-unit cube: the cube fills the whole picture.
  const fs::path narrow = write_gltf_with_camera(
      dir, "narrow", R"({"type": "perspective", "perspective": {"yfov": 0.05, "znear": 0.1, "zfar": 100}})", "[0, 0, 10]");
  const Coverage framed = coverage_of(render_png(narrow, "", dir / "framed.png"));
  EXPECT_GT(framed.zero, 0);  // framed: a margin around the cube
  const Coverage seen = coverage_of(render_png(narrow, "--camera-from-file", dir / "narrow.png"));
  EXPECT_EQ(seen.one, 64 * 48);  // through the file's camera: the cube's face, edge to edge

  // An orthographic camera with ymag 5 (a view 10 tall): the 2-unit face covers a fifth of the height.
  const fs::path ortho = write_gltf_with_camera(
      dir, "ortho", R"({"type": "orthographic", "orthographic": {"xmag": 5, "ymag": 5, "znear": 0.1, "zfar": 100}})",
      "[0, 0, 10]");
  const Coverage o = coverage_of(render_png(ortho, "--camera-from-file", dir / "ortho.png"));
  EXPECT_NEAR(o.rows, 48.0 / 5.0, 1.5);
  EXPECT_NEAR(o.columns, 48.0 / 5.0, 1.5);  // square pixels: as wide as it is tall
  EXPECT_NEAR(o.centre_x, 32.0, 1.0);

  const fs::path out = dir / "x.png";
  expect_clean_failure(run_shadelab("render " + quote(write_box_obj(dir).string()) + " --camera-from-file -o " + quote(out.string())),
                       "the file has no camera");
  expect_clean_failure(run_shadelab("render " + quote(narrow.string()) + " --camera-from-file --view top -o " + quote(out.string())),
                       "--camera-from-file: cannot be combined with --view");
  expect_clean_failure(run_shadelab("render showcase --camera-from-file -o " + quote(out.string())), "needs a model file");
  EXPECT_FALSE(fs::exists(out));
}

TEST(Thumbnail, MaxSecondsStopsThePathTracerWithAValidPicture) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path out = dir / "budget.png";
  const auto r = run_shadelab("render " + quote(write_box_obj(dir).string()) +
                              " --backend path --spp 1000000 --max-seconds 0.5 --width 32 --height 24 -o " + quote(out.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--max-seconds"), std::string::npos) << r.output;
  EXPECT_EQ(shadelab::read_image(out.string()).width, 32);
}

}  // namespace
