// tests/cli/bake_cli_test.cpp — `shadelab bake`, `--lighting baked`, `--backend radiosity` and `render --orbit`
// through the real binary.
//
// Owns: CLI tests of the view-independent light. Must not touch: library code.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "shadelab/image/io.hpp"
#include "shadelab/scene/load.hpp"
#include "support/support.hpp"

namespace {

using namespace shadelab;
using namespace shadelab::test;
namespace fs = std::filesystem;

// A 2 × 2 plane (4 × 4 quads, a vertex at the centre) of ρd = 0.5 under a point light 1 above its centre, of
// Φ = 4π²: Lambert's L = (ρd/π)·cosθ·Φ/(4πd²) is 0.5 at the centre, cos³θ/d² less toward the edges.
std::string lamp_over_plane(const fs::path& dir) {
  const fs::path path = dir / "lamp.json";
  std::ofstream(path) << R"({
    "camera": { "eye": [0, 3, 0.001], "target": [0, 0, 0], "fov_y": 30 },
    "settings": { "lighting": "lambert", "ambient": [0, 0, 0] },
    "materials": { "grey": { "ambient": [0, 0, 0], "diffuse": [0.5, 0.5, 0.5], "specular": [0, 0, 0] } },
    "lights": [ { "type": "point", "position": [0, 1, 0], "power": 39.4784176 } ],
    "objects": [ { "primitive": "plane", "size": [2, 2], "segments": [4, 4], "material": "grey" } ]
  })";
  return path.string();
}

// The vertex colour nearest to `p`.
Vec3 colour_near(const Scene& scene, Vec3 p) {
  float best = 1e30f;
  Vec3 colour(-1.0f);
  for (const Mesh& mesh : scene.meshes)
    for (std::size_t v = 0; v < mesh.positions.size() && v < mesh.colors.size(); ++v)
      if (const float d = glm::length(mesh.positions[v] - p); d < best) {
        best = d;
        colour = mesh.colors[v];
      }
  return colour;
}

TEST(BakeCli, PlyAndGlbStoreLambertsLightAtTheVertices) {
  const fs::path dir = output_dir();
  const std::string scene = lamp_over_plane(dir);
  for (const char* extension : {".ply", ".glb"}) {
    const std::string baked = (dir / (std::string("baked") + extension)).string();
    const CommandResult result = run_shadelab("bake " + quote(scene) + " -o " + quote(baked));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const Scene loaded = load_any(baked);
    // Centre: 0.5. A corner (1, 0, 1): d = √3, cosθ = 1/√3, L = 0.5·cosθ/d² = 0.5/3^1.5.
    EXPECT_NEAR(colour_near(loaded, Vec3(0.0f)).g, 0.5f, 2e-3f) << extension;
    EXPECT_NEAR(colour_near(loaded, Vec3(1, 0, 1)).g, 0.5f / std::pow(3.0f, 1.5f), 2e-3f) << extension;
  }
}

TEST(BakeCli, ToleranceSplitsWhereTheLightCurves) {
  const fs::path dir = output_dir();
  const std::string scene = lamp_over_plane(dir);
  const std::string coarse = (dir / "coarse.ply").string(), fine = (dir / "fine.ply").string();
  ASSERT_EQ(run_shadelab("bake " + quote(scene) + " -q --tolerance 10 -o " + quote(coarse)).exit_code, 0);
  ASSERT_EQ(run_shadelab("bake " + quote(scene) + " -q --tolerance 0.005 -o " + quote(fine)).exit_code, 0);
  const std::size_t coarse_triangles = load_any(coarse).triangle_count(), fine_triangles = load_any(fine).triangle_count();
  EXPECT_EQ(coarse_triangles, 32u);  // the plane's own 4 × 4 × 2
  EXPECT_GT(fine_triangles, 4 * coarse_triangles);
  // The bound on the cuts holds: at most 4^depth triangles per input triangle.
  const std::string capped = (dir / "capped.ply").string();
  ASSERT_EQ(run_shadelab("bake " + quote(scene) + " -q --tolerance 0.0001 --subdivisions 1 -o " + quote(capped)).exit_code, 0);
  EXPECT_LE(load_any(capped).triangle_count(), 4 * coarse_triangles);
}

TEST(BakeCli, BakedLightingDrawsTheStoredLightUnlit) {
  const fs::path dir = output_dir();
  const std::string baked = (dir / "baked.ply").string(), image = (dir / "baked.pfm").string();
  ASSERT_EQ(run_shadelab("bake " + quote(lamp_over_plane(dir)) + " -q -o " + quote(baked)).exit_code, 0);
  // Seen from straight above, the centre pixel is the centre vertex's light (its material of 0.8 not read).
  const CommandResult result = run_shadelab("render " + quote(baked) + " --view top --lighting baked --width 33 --height 33 -o " +
                                            quote(image));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NEAR(read_image(image).pixels[16 * 33 + 16].g, 0.5f, 0.01f);
}

TEST(BakeCli, MistakesAreOneLineAndLeaveNoFile) {
  const fs::path dir = output_dir();
  const std::string wrong = (dir / "baked.obj").string();
  expect_clean_failure(run_shadelab("bake cornell -o " + quote(wrong)), "-o");
  EXPECT_FALSE(fs::exists(wrong));
  expect_clean_failure(run_shadelab("bake cornell --lighting baked -o " + quote((dir / "b.ply").string())), "--lighting");
  expect_clean_failure(run_shadelab("render cornell --lighting shiny -o " + quote((dir / "b.png").string())), "baked");
  EXPECT_FALSE(fs::exists(dir / "b.ply"));
}

TEST(RadiosityCli, ShowsItsProgressAndIsQuietWithQ) {
  const fs::path dir = output_dir();
  const std::string image = (dir / "cornell.png").string();
  const CommandResult loud = run_shadelab("render cornell --backend radiosity --patch-size 0.5 --width 32 --height 32 -o " + quote(image));
  ASSERT_EQ(loud.exit_code, 0) << loud.output;
  EXPECT_NE(loud.output.find("radiosity: "), std::string::npos) << loud.output;
  EXPECT_NE(loud.output.find("% of the power unshot"), std::string::npos) << loud.output;
  EXPECT_TRUE(fs::exists(image));
  const CommandResult quiet =
      run_shadelab("render cornell --backend radiosity --patch-size 0.5 --width 32 --height 32 -q -o " + quote(image));
  ASSERT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.output, "");
}

TEST(RadiosityCli, SceneFilesNameTheNewModes) {
  const fs::path dir = output_dir();
  const fs::path scene = dir / "modes.json";
  std::ofstream(scene) << R"({ "settings": { "lighting": "baked", "backend": "radiosity", "patch_size": 1, "width": 8, "height": 8 },
    "objects": [ { "primitive": "plane" } ] })";
  const CommandResult result = run_shadelab("render " + quote(scene.string()) + " -q -o " + quote((dir / "m.png").string()));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  const fs::path bad = dir / "bad.json";
  std::ofstream(bad) << R"({ "settings": { "patch_size": -1 }, "objects": [ { "primitive": "plane" } ] })";
  expect_clean_failure(run_shadelab("render " + quote(bad.string()) + " -o " + quote((dir / "b.png").string())), "patch_size");
}

TEST(OrbitCli, WritesNumberedFramesTurningAboutTheTarget) {
  const fs::path dir = output_dir();
  const std::string out = (dir / "frame.png").string();
  const CommandResult result = run_shadelab("render cornell --orbit --frames 4 --width 24 --height 24 -o " + quote(out));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(fs::exists(dir / ("frame-000" + std::to_string(i) + ".png"))) << i;
  EXPECT_FALSE(fs::exists(dir / "frame-0004.png"));
  EXPECT_NE(read_image((dir / "frame-0000.png").string()).pixels, read_image((dir / "frame-0001.png").string()).pixels);
  expect_clean_failure(run_shadelab("render cornell --frames 4 -o " + quote(out)), "--frames");
}

// An .apng output is one animated PNG: its acTL chunk counts the frames, and a plain PNG reader shows the
// first one, which is the first numbered frame.
TEST(OrbitCli, ApngHoldsEveryFrameAndShowsTheFirstToPlainReaders) {
  const fs::path dir = output_dir();
  const std::string animation = (dir / "flight.apng").string();
  const CommandResult result = run_shadelab("render cornell --orbit --frames 3 --width 24 --height 24 -q -o " + quote(animation));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::ifstream in(animation, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t actl = bytes.find("acTL");
  ASSERT_NE(actl, std::string::npos);
  EXPECT_EQ(static_cast<unsigned char>(bytes[actl + 7]), 3u);  // num_frames, big-endian
  std::size_t fdat = 0, count = 0;
  while ((fdat = bytes.find("fdAT", fdat + 1)) != std::string::npos) ++count;
  EXPECT_EQ(count, 2u);  // frames 1 and 2; frame 0 is the IDAT
  fs::copy_file(animation, dir / "flight-as.png");
  ASSERT_EQ(run_shadelab("render cornell --orbit --frames 3 --width 24 --height 24 -q -o " + quote((dir / "frame.png").string())).exit_code, 0);
  EXPECT_EQ(read_image((dir / "flight-as.png").string()).pixels, read_image((dir / "frame-0000.png").string()).pixels);
}

}  // namespace
