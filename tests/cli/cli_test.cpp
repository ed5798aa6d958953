// The real `shadelab` binary: its commands, its output files, and every kind of bad input
// (one clear line on stderr, exit code 2, and no output file written or clobbered).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "shadelab/image/encode.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/ray/embree_accel.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;
using shadelab::test::expect_clean_failure;
using shadelab::test::quote;
using shadelab::test::run_shadelab;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(Cli, HelpAndVersion) {
  const auto help = run_shadelab("--help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* word : {"render", "scenes", "sheet"}) EXPECT_NE(help.output.find(word), std::string::npos) << word;
  const auto render_help = run_shadelab("render --help");
  EXPECT_EQ(render_help.exit_code, 0);
  for (const char* flag : {"--width", "--height", "--lighting", "--shading", "--backend", "--threads"})
    EXPECT_NE(render_help.output.find(flag), std::string::npos) << flag;
  const auto version = run_shadelab("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("shadelab 0."), std::string::npos) << version.output;
}

TEST(Cli, ScenesListsTheBuiltIns) {
  const auto r = run_shadelab("scenes");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* name : {"showcase", "cornell", "spheres"}) EXPECT_NE(r.output.find(name), std::string::npos) << name;
}

TEST(Cli, RenderWithoutASceneRendersTheShowcase) {
  const fs::path out = shadelab::test::output_dir() / "default.png";
  const auto r = run_shadelab("render -o " + quote(out.string()) + " --width 64 --height 48");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << "says where it wrote: " << r.output;
  const shadelab::Image image = shadelab::read_image(out.string());
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 48);
  float brightest = 0;
  for (const auto& p : image.pixels) brightest = std::max(brightest, shadelab::max_component(p));
  EXPECT_GT(brightest, 0.2f) << "the showcase is lit";
}

TEST(Cli, EveryModelCombinationAndFormat) {
  const fs::path dir = shadelab::test::output_dir();
  for (const char* lighting : {"lambert", "phong", "blinn-phong", "gl", "none"})
    for (const char* shading : {"flat", "gouraud", "phong"}) {
      const fs::path out = dir / (std::string(lighting) + "-" + shading + ".ppm");
      const auto r = run_shadelab("render spheres -q --width 40 --height 30 --lighting " + std::string(lighting) +
                                  " --shading " + shading + " -o " + quote(out.string()));
      ASSERT_EQ(r.exit_code, 0) << r.output;
      EXPECT_TRUE(r.output.empty()) << "-q prints nothing: " << r.output;
      EXPECT_EQ(shadelab::read_image(out.string()).width, 40);
    }
  for (const char* ext : {"png", "ppm", "pfm", "exr"}) {
    const fs::path out = dir / (std::string("cornell.") + ext);
    ASSERT_EQ(run_shadelab("render cornell -q --width 32 --height 24 -o " + quote(out.string())).exit_code, 0) << ext;
    EXPECT_TRUE(fs::exists(out)) << ext;
  }
}

TEST(Cli, ThreadCountDoesNotChangeTheImage) {
  const fs::path dir = shadelab::test::output_dir();
  std::string first;
  for (int threads : {1, 2, 5}) {
    std::string name = "t";  // appended, not "t" + ...: GCC 12's -Wrestrict misfires on that
    name += std::to_string(threads);
    const fs::path out = dir / (name + ".pfm");
    ASSERT_EQ(run_shadelab("render showcase -q --width 97 --height 61 --threads " + std::to_string(threads) + " -o " +
                           quote(out.string()))
                  .exit_code,
              0);
    const std::string bytes = read_bytes(out);
    if (first.empty()) first = bytes;
    EXPECT_EQ(bytes, first) << "threads=" << threads;
  }
}

TEST(Cli, BadFlagsAndValues) {
  const std::string out = quote((shadelab::test::output_dir() / "x.png").string());
  expect_clean_failure(run_shadelab("render -o " + out + " --bogus"), "--bogus");
  expect_clean_failure(run_shadelab("render -o " + out + " --width 0"), "--width");
  expect_clean_failure(run_shadelab("render -o " + out + " --width abc"), "abc");
  expect_clean_failure(run_shadelab("render -o " + out + " --width 1000000"), "--width");
  expect_clean_failure(run_shadelab("render -o " + out + " --lighting cel"), "cel");
  expect_clean_failure(run_shadelab("render -o " + out + " --shading smooth"), "smooth");
  expect_clean_failure(run_shadelab("render -o " + out + " --threads -1"), "--threads");
  expect_clean_failure(run_shadelab("render -o " + out + " --ambient 1 2"), "--ambient");
  expect_clean_failure(run_shadelab("render -o " + out + " --exposure nan"), "--exposure");
  expect_clean_failure(run_shadelab("render showcase"), "-o");
  expect_clean_failure(run_shadelab("frobnicate"), "frobnicate");
  expect_clean_failure(run_shadelab(""), "subcommand");
  EXPECT_FALSE(fs::exists(shadelab::test::output_dir() / "x.png"));
}

// --accel picks the ray back ends' accelerator: Embree and the BVH draw the same picture (8-bit PNGs
// within one step on 99.9% of the pixels); an unknown name, or embree in a build without it, is one
// line and exit 2, with no file written.
TEST(Cli, AccelChoosesTheRayAccelerator) {
  const fs::path dir = shadelab::test::output_dir();
  const std::string common = "render showcase -q --backend ray --shadows --width 96 --height 72 ";
  const fs::path bvh = dir / "bvh.png", embree = dir / "embree.png";
  ASSERT_EQ(run_shadelab(common + "--accel bvh -o " + quote(bvh.string())).exit_code, 0);
  if (shadelab::embree_available()) {
    const auto r = run_shadelab(common + "--accel embree -o " + quote(embree.string()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const shadelab::Image a = shadelab::read_image(bvh.string()), b = shadelab::read_image(embree.string());
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    long over = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
      for (int c = 0; c < 3; ++c)
        if (std::abs(shadelab::quantize_8bit(shadelab::linear_to_srgb(a.pixels[i][c])) -
                     shadelab::quantize_8bit(shadelab::linear_to_srgb(b.pixels[i][c]))) > 1) {
          ++over;
          break;
        }
    EXPECT_LE(static_cast<double>(over), 0.001 * static_cast<double>(a.pixels.size()));
  } else {
    expect_clean_failure(run_shadelab(common + "--accel embree -o " + quote(embree.string())), "--accel");
    EXPECT_FALSE(fs::exists(embree));
  }
  expect_clean_failure(run_shadelab(common + "--accel optix -o " + quote((dir / "x.png").string())), "optix");
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(Cli, BadInputFilesNameTheFileAndThePlace) {
  const fs::path dir = shadelab::test::output_dir();
  const std::string out = quote((dir / "x.png").string());
  expect_clean_failure(run_shadelab("render no-such-scene.json -o " + out), "no-such-scene.json");
  expect_clean_failure(run_shadelab("render nosuchbuiltin -o " + out), "nosuchbuiltin");
  write_text(dir / "syntax.json", "{\n  \"camera\": {\n    \"eye\": [0, 1,, 5]\n  }\n}\n");
  expect_clean_failure(run_shadelab("render " + quote((dir / "syntax.json").string()) + " -o " + out), "line 3");
  write_text(dir / "typo.json", R"({"lights": [{"type": "point", "positon": [0, 1, 0]}]})");
  expect_clean_failure(run_shadelab("render " + quote((dir / "typo.json").string()) + " -o " + out),
                       "lights[0].positon");
  write_text(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  expect_clean_failure(run_shadelab("render " + quote((dir / "bad.obj").string()) + " -o " + out), "bad.obj");
  expect_clean_failure(run_shadelab("render showcase -o " + quote((dir / "x.bmpx").string())), ".bmpx");
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(Cli, AFailedRenderNeverClobbersAnExistingFile) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path out = dir / "keep.png";
  write_text(out, "precious");
  write_text(dir / "broken.json", R"({"settings": {"width": -3}})");
  const auto r = run_shadelab("render " + quote((dir / "broken.json").string()) + " -o " + quote(out.string()));
  expect_clean_failure(r, "settings.width");
  EXPECT_EQ(read_bytes(out), "precious");
  // Writing into a folder that does not exist fails cleanly too.
  expect_clean_failure(run_shadelab("render showcase --width 8 --height 8 -o " + quote((dir / "nope/x.png").string())),
                       "nope");
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << entry.path();
}

TEST(Cli, AnObjModelIsFramedAndLit) {
  // No scene file: the model is framed from a three-quarter view and lit by the default rig, so it
  // fills a good part of the picture and is lit.
  const fs::path out = shadelab::test::output_dir() / "model.pfm";
  const auto r = run_shadelab("render " + quote(shadelab::test::data_path("models/octahedron.obj").string()) +
                              " --width 64 --height 64 -o " + quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const shadelab::Image image = shadelab::read_image(out.string());
  int covered = 0, left = 64, right = 0, top = 64, bottom = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (shadelab::max_component(image.at(x, y)) > 0.2f) {
        ++covered;
        left = std::min(left, x), right = std::max(right, x), top = std::min(top, y), bottom = std::max(bottom, y);
      }
  EXPECT_GT(covered, 64 * 64 / 5) << "the model fills the frame";
  EXPECT_GT(left, 0);
  EXPECT_LT(right, 63);
  EXPECT_GT(top, 0);
  EXPECT_LT(bottom, 63);  // ... and all of it is in the frame
}

TEST(Cli, OrthographicAndTriangleBudget) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path out = dir / "ortho.png";
  ASSERT_EQ(run_shadelab("render showcase -q --ortho --width 32 --height 24 -o " + quote(out.string())).exit_code, 0);
  EXPECT_TRUE(fs::exists(out));
  expect_clean_failure(run_shadelab("render showcase --max-triangles 10 -o " + quote((dir / "big.png").string())),
                       "--max-triangles 10");
  EXPECT_FALSE(fs::exists(dir / "big.png"));
}

TEST(Cli, AStoppedPathTraceLeavesAValidImage) {
  // Ctrl-C (SIGINT) after about two seconds of a render that would take hours: the picture so far is
  // written, whole, and the command says it stopped early (exit code 130, as a shell reports Ctrl-C).
  const fs::path out = shadelab::test::output_dir() / "stopped.pfm";
  const std::string command = "timeout --preserve-status -s INT 2 " + quote(SHADELAB_BINARY) +
                              " render cornell --backend path --spp 1000000 --width 48 --height 48 -o " +
                              quote(out.string()) + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const shadelab::Image image = shadelab::read_image(out.string());
  ASSERT_EQ(image.width, 48);
  double sum = 0;
  for (const auto& p : image.pixels) sum += p.x + p.y + p.z;
  EXPECT_GT(sum, 0.0) << "the image has the light gathered so far";
}

TEST(Cli, WarnsWhenTheShadingModelIgnoresABumpMap) {
  const fs::path dir = shadelab::test::output_dir();
  shadelab::write_image((dir / "height.png").string(), shadelab::Image(8, 8, shadelab::Vec3(0.5f)));
  write_text(dir / "bumpy.json", R"({"materials": {"b": {"bump_map": "height.png"}},
      "lights": [{"type": "point", "position": [0, 3, 0], "power": 300}],
      "objects": [{"primitive": "plane", "material": "b"}]})");
  const std::string base = "render " + quote((dir / "bumpy.json").string()) + " --width 16 --height 16 -o ";
  const auto gouraud = run_shadelab(base + quote((dir / "g.png").string()) + " --shading gouraud");
  EXPECT_EQ(gouraud.exit_code, 0) << gouraud.output;
  EXPECT_NE(gouraud.output.find("warning: material \"b\": bump and normal maps act under phong shading only"),
            std::string::npos) << gouraud.output;
  const auto phong = run_shadelab(base + quote((dir / "p.png").string()) + " --shading phong");
  EXPECT_EQ(phong.output.find("warning"), std::string::npos) << phong.output;
}

TEST(Cli, SheetRendersAGrid) {
  const fs::path out = shadelab::test::output_dir() / "sheet.png";
  const auto r = run_shadelab("sheet spheres --cell-width 40 --cell-height 30 -o " + quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 x 3 tiles of 40x30"), std::string::npos) << r.output;
  const shadelab::Image sheet = shadelab::read_image(out.string());
  EXPECT_GT(sheet.width, 3 * 40) << "three tiles and the row labels";
  EXPECT_GT(sheet.height, 3 * 30) << "three tiles and the column labels";
}

TEST(Cli, ASceneWithNothingToDrawIsAMistake) {
  const fs::path dir = shadelab::test::output_dir();
  write_text(dir / "empty.json", "{}");
  write_text(dir / "no-objects.json", R"({"lights": [{"type": "point", "position": [0, 2, 0]}], "objects": []})");
  for (const char* scene : {"empty.json", "no-objects.json"}) {
    for (const char* command : {"render", "sheet"}) {
      const fs::path out = dir / (std::string(command) + "-" + scene + ".png");
      expect_clean_failure(run_shadelab(std::string(command) + " " + quote((dir / scene).string()) + " -o " +
                                        quote(out.string())),
                           "nothing to render");
      EXPECT_FALSE(fs::exists(out)) << command << " " << scene;
    }
    expect_clean_failure(run_shadelab("render " + quote((dir / scene).string()) + " --backend path -o " +
                                      quote((dir / "path.png").string())),
                         "objects");
  }
}

TEST(Cli, WarnsAboutAMaterialThatReflectsMoreThanItReceives) {
  const fs::path dir = shadelab::test::output_dir();
  write_text(dir / "bright.json", R"({"materials": {"glowing": {"diffuse": [1.5, 0.2, 0.2]}},
      "lights": [{"type": "point", "position": [0, 3, 0]}],
      "objects": [{"primitive": "sphere", "material": "glowing"}]})");
  const std::string scene = quote((dir / "bright.json").string());
  const auto r = run_shadelab("render " + scene + " --width 16 --height 16 -o " + quote((dir / "b.png").string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;  // a warning, not a refusal
  EXPECT_NE(r.output.find("warning: material 'glowing': diffuse reflectance (1.5"), std::string::npos) << r.output;
  const auto gl = run_shadelab("render " + scene + " --lighting gl --width 16 --height 16 -o " +
                               quote((dir / "g.png").string()));
  EXPECT_EQ(gl.output.find("warning"), std::string::npos) << "OpenGL colours may exceed 1: " << gl.output;
}

}  // namespace

namespace {

// The path tracer has its own BRDF: the status line names it instead of lighting and shading models,
// a warning says which of the flags given it ignores, and --path-brdf (or "path_brdf") picks it.
TEST(Cli, PathTracerNamesItsBrdfAndWarnsOfTheFlagsItIgnores) {
  const fs::path dir = shadelab::test::output_dir();
  const std::string out = quote((dir / "path-brdf.png").string());
  const std::string base = "render showcase --backend path --spp 1 --width 16 --height 12 -o " + out;
  const auto physical = run_shadelab(base + " --lighting phong --shading gouraud");
  ASSERT_EQ(physical.exit_code, 0) << physical.output;
  EXPECT_NE(physical.output.find("physical BRDF (Lambert + normalised Phong), path"), std::string::npos) << physical.output;
  EXPECT_EQ(physical.output.find("phong lighting"), std::string::npos) << physical.output;
  EXPECT_NE(physical.output.find("warning: the path tracer ignores --lighting phong"), std::string::npos) << physical.output;
  EXPECT_NE(physical.output.find("warning: the path tracer ignores --shading gouraud"), std::string::npos) << physical.output;

  const auto lecture = run_shadelab(base + " --lighting phong --path-brdf lecture");
  ASSERT_EQ(lecture.exit_code, 0) << lecture.output;
  EXPECT_NE(lecture.output.find("lecture BRDF (phong lighting), path"), std::string::npos) << lecture.output;
  EXPECT_EQ(lecture.output.find("warning"), std::string::npos) << lecture.output;

  const fs::path scene = dir / "path-brdf.json";
  write_text(scene, R"({ "settings": { "backend": "path", "path_brdf": "lecture", "spp": 1, "width": 8, "height": 8 },
    "objects": [ { "primitive": "sphere" } ], "lights": [ { "type": "point", "position": [2, 2, 2] } ] })");
  const auto from_file = run_shadelab("render " + quote(scene.string()) + " -o " + out);
  ASSERT_EQ(from_file.exit_code, 0) << from_file.output;
  EXPECT_NE(from_file.output.find("lecture BRDF"), std::string::npos) << from_file.output;

  const auto ray = run_shadelab("render showcase --width 16 --height 12 --backend ray -o " + out);
  EXPECT_NE(ray.output.find("blinn-phong lighting, phong shading, ray"), std::string::npos) << ray.output;

  const auto bad = run_shadelab(base + " --path-brdf energy");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--path-brdf"), std::string::npos) << bad.output;
}

}  // namespace
