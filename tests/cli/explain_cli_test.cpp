// `shadelab explain`: the real binary's --json agrees with the files `shadelab render` writes — the 8-bit
// value with the PNG's bytes exactly, the linear value with the PFM's floats — on built-ins, a scene file
// and a model file, raster and ray; a background pixel says so; every mistake is one line and exit code 2.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "shadelab/image/io.hpp"
#include "support/support.hpp"

namespace {

using shadelab::test::expect_clean_failure;
using shadelab::test::quote;
using shadelab::test::run_shadelab;

bool has(const std::string& output, const std::string& needle) { return output.find(needle) != std::string::npos; }

struct Rendered {
  shadelab::Image png, pfm;
};

Rendered render_both(const std::filesystem::path& dir, const std::string& scene, const std::string& flags) {
  const std::string png = (dir / "picture.png").string(), pfm = (dir / "picture.pfm").string();
  for (const std::string& out : {png, pfm}) {
    const auto r = run_shadelab("render " + quote(scene) + " -q -o " + quote(out) + " " + flags);
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
  return {shadelab::read_image(png), shadelab::read_image(pfm)};
}

// The explained pixel against the two files, and the JSON fields a script reads.
void expect_explains(const std::string& scene, const std::string& flags, const Rendered& files, int x, int y) {
  const auto r = run_shadelab("explain " + quote(scene) + " --pixel " + std::to_string(x) + "," + std::to_string(y) +
                              " --json " + flags);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);  // nothing but the object on stdout
  const std::string where = scene + " " + flags + " pixel " + std::to_string(x) + "," + std::to_string(y);
  EXPECT_EQ(j.at("pixel"), nlohmann::json::array({x, y})) << where;
  const shadelab::Vec3 png = files.png.at(x, y), pfm = files.pfm.at(x, y);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(j.at("srgb8")[c].get<int>(), static_cast<int>(std::lround(png[c] * 255.0f))) << where << " channel " << c;
    EXPECT_EQ(j.at("linear")[c].get<float>(), pfm[c]) << where << " channel " << c;
  }
  for (const char* field : {"radiance", "explained", "linear", "srgb8"}) EXPECT_EQ(j.at(field).size(), 3u) << field;
  if (!j.at("hit").get<bool>()) {
    EXPECT_EQ(j.at("background").size(), 3u);
    return;
  }
  if (!j.contains("lights") && !j.contains("vertices")) {  // textured Gouraud / flat: the value, not the terms
    EXPECT_TRUE(j.at("textured").get<bool>()) << where;
    EXPECT_FALSE(j.at("notes").empty()) << where;
    return;
  }
  // The lit point's terms at the top level (Phong shading, ray hits); per vertex under Gouraud.
  const bool gouraud = j.at("shading") == "gouraud";
  const nlohmann::json& lit = gouraud ? j.at("vertices").at(0) : j;
  if (gouraud) {
    EXPECT_EQ(j.at("vertices").size(), 3u) << where;
  }
  for (const char* field : {"emission", "global_ambient", "sum"}) EXPECT_EQ(lit.at(field).size(), 3u) << where << field;
  ASSERT_FALSE(lit.at("lights").empty()) << where;
  for (const nlohmann::json& light : lit.at("lights"))
    for (const char* term : {"ambient", "diffuse", "specular", "L"}) EXPECT_EQ(light.at(term).size(), 3u) << where << term;
}

TEST(ExplainCli, JsonAgreesWithTheRenderedPngAndPfmOnBuiltInsRasterAndRay) {
  for (const std::string backend : {"raster", "ray"})
    for (const std::string shading : {"phong", "gouraud", "flat"}) {
      const std::string flags = "--width 96 --height 72 --exposure 0.5 --backend " + backend + " --shading " + shading;
      const Rendered files = render_both(shadelab::test::output_dir(), "showcase", flags);
      for (const auto& [x, y] : {std::pair{48, 36}, std::pair{20, 50}, std::pair{70, 30}, std::pair{2, 2}})
        expect_explains("showcase", flags, files, x, y);
    }
}

// A scene with every light type, a two-sided material and a textured one (whose pixels explain their value
// but not yet their terms).
std::string write_scene(const std::filesystem::path& dir) {
  const std::string texture = shadelab::test::data_path("models/textures/red.png").string();
  const std::string path = (dir / "scene.json").string();
  std::ofstream(path) << R"({
  "camera": { "eye": [0, 1.5, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45, "near": 0.1, "far": 100 },
  "settings": { "two_sided": true, "ambient": [0.1, 0.1, 0.1] },
  "materials": {
    "blue": { "diffuse": [0.1, 0.2, 0.8], "specular": [0.5, 0.5, 0.5], "shininess": 20, "back": { "diffuse": [0.8, 0.1, 0] } },
    "bricks": { "diffuse": [0.9, 0.9, 0.9], "diffuse_map": ")" + texture + R"(" }
  },
  "lights": [
    { "type": "point", "position": [2, 4, 2], "power": 300 },
    { "type": "directional", "direction": [-1, -1, -1], "intensity": 1 },
    { "type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "power": 80, "cutoff": 30, "exponent": 8 },
    { "type": "gl", "position": [1, 2, 3, 1], "diffuse": [0.3, 0.3, 0.3], "specular": [1, 1, 1] }
  ],
  "objects": [
    { "primitive": "sphere", "radius": 1, "material": "blue" },
    { "primitive": "plane", "size": [6, 6], "material": "bricks", "transform": { "translate": [0, -1, 0] } }
  ]
})";
  return path;
}

TEST(ExplainCli, WorksOnASceneFileAndAModelFile) {
  const auto dir = shadelab::test::output_dir();
  const std::string scene = write_scene(dir);
  const std::string model = shadelab::test::data_path("models/octahedron.obj").string();
  for (const std::string& file : {scene, model})
    for (const std::string shading : {"gouraud", "phong"}) {
      const std::string flags = "--width 80 --height 60 --lighting gl --shading " + shading;
      const Rendered files = render_both(dir, file, flags);
      for (const auto& [x, y] : {std::pair{40, 30}, std::pair{36, 22}, std::pair{40, 55}, std::pair{0, 0}})
        expect_explains(file, flags, files, x, y);
    }
  // The textured floor: under Phong shading its terms with the texel applied; under Gouraud a note says what
  // it leaves out.
  const auto phong = run_shadelab("explain " + quote(scene) + " --pixel 40,57 --width 80 --height 60 --json");
  ASSERT_EQ(phong.exit_code, 0) << phong.output;
  const nlohmann::json j = nlohmann::json::parse(phong.output);
  EXPECT_TRUE(j.at("textured").get<bool>()) << phong.output;
  EXPECT_EQ(j.at("mapped_normal").size(), 3u) << phong.output;
  EXPECT_FALSE(j.at("lights").empty()) << phong.output;
  const auto gouraud = run_shadelab("explain " + quote(scene) + " --pixel 40,57 --width 80 --height 60 --json --shading gouraud");
  ASSERT_EQ(gouraud.exit_code, 0) << gouraud.output;
  EXPECT_FALSE(nlohmann::json::parse(gouraud.output).at("notes").empty()) << gouraud.output;
}

TEST(ExplainCli, TextNamesTheFormulasAndABackgroundPixelSaysSo) {
  const auto lit = run_shadelab("explain showcase --pixel 80,60 --width 160 --height 120");
  ASSERT_EQ(lit.exit_code, 0) << lit.output;
  for (const char* needle : {"material \"red plastic\"", "N.L", "N.H", "att*spot", "sum  L =", "sRGB curve", "8 bits"})
    EXPECT_TRUE(has(lit.output, needle)) << needle << "\n" << lit.output;
  const auto flat = run_shadelab("explain showcase --pixel 80,60 --width 160 --height 120 --shading flat --lighting gl");
  ASSERT_EQ(flat.exit_code, 0) << flat.output;
  EXPECT_TRUE(has(flat.output, "provoking vertex")) << flat.output;
  const auto background = run_shadelab("explain spheres --pixel 0,0 --width 64 --height 48 --background 0.5 0.25 0");
  ASSERT_EQ(background.exit_code, 0) << background.output;
  EXPECT_TRUE(has(background.output, "the pixel is the background (0.5, 0.25, 0)")) << background.output;
}

TEST(ExplainCli, EveryMistakeIsOneLineAndExitCode2) {
  for (const std::string pixel : {"12", "a,b", "1.5,2", "3,", ",4", "1,2,3", "-1,0", "64,0", "0,48"})
    expect_clean_failure(run_shadelab("explain spheres --width 64 --height 48 --pixel " + quote(pixel)), "--pixel");
  expect_clean_failure(run_shadelab("explain spheres --width 64 --height 48"), "--pixel");  // required
  expect_clean_failure(run_shadelab("explain spheres --width 64 --height 48 --pixel 1,1 --backend path"), "--backend");
  expect_clean_failure(run_shadelab("explain spheres --width 64 --height 48 --pixel 1,1 --samples 4"), "--samples");
  expect_clean_failure(run_shadelab("explain no-such-scene --pixel 1,1"), "no-such-scene");
}

}  // namespace
