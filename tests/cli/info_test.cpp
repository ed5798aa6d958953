// `shadelab info FILE`: the real binary prints a model's counts, world bounds and warnings (exit 0),
// and a bad file as one line with exit code 2.
#include <gtest/gtest.h>

#include <fstream>

#include "scene/model_writers.hpp"
#include "shadelab/scene/primitives.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;
using shadelab::test::quote;
using shadelab::test::run_shadelab;

bool has(const std::string& output, const std::string& needle) { return output.find(needle) != std::string::npos; }

TEST(Info, PrintsCountsAndBounds) {
  const auto r = run_shadelab("info " + quote(shadelab::test::data_path("models/octahedron.obj").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "meshes:    1\n")) << r.output;
  EXPECT_TRUE(has(r.output, "triangles: 8\n")) << r.output;
  EXPECT_TRUE(has(r.output, "vertices:  24\n")) << "crease-angle normals split the corners: " << r.output;
  EXPECT_TRUE(has(r.output, "materials: 1\n")) << r.output;
  EXPECT_TRUE(has(r.output, "lights:    0\n")) << r.output;
  EXPECT_TRUE(has(r.output, "cameras:   0\n")) << r.output;
  EXPECT_TRUE(has(r.output, "bounds:    min (-1, -1, -1) max (1, 1, 1) size (2, 2, 2)")) << r.output;
  EXPECT_TRUE(has(r.output, "warnings:  0\n")) << r.output;
}

// Bounds by the renderer's rule: an STL file is +Z up and turned to +Y up, (x, y, z) → (x, z, −y);
// --up overrides it for any format.
TEST(Info, BoundsFollowTheUpAxisRule) {
  const fs::path dir = shadelab::test::output_dir();
  shadelab::Mesh box = shadelab::make_cube(1.0f);
  for (shadelab::Vec3& p : box.positions) p = (p + shadelab::Vec3(0.5f)) * shadelab::Vec3(1.0f, 2.0f, 3.0f);
  shadelab::test::write_file(dir / "box.stl", shadelab::test::to_stl_binary(box));
  shadelab::test::write_file(dir / "box.obj", shadelab::test::to_obj(box));
  const std::string turned = "bounds:    min (0, 0, -2) max (1, 3, 0) size (1, 3, 2)\n";
  const std::string as_written = "bounds:    min (0, 0, 0) max (1, 2, 3) size (1, 2, 3)\n";
  const auto stl = run_shadelab("info " + quote((dir / "box.stl").string()));
  ASSERT_EQ(stl.exit_code, 0) << stl.output;
  EXPECT_TRUE(has(stl.output, turned)) << stl.output;
  EXPECT_TRUE(has(stl.output, "up:        the file's +Z, shown as +Y\n")) << stl.output;
  EXPECT_TRUE(has(run_shadelab("info --up y " + quote((dir / "box.stl").string())).output, as_written));
  EXPECT_TRUE(has(run_shadelab("info " + quote((dir / "box.obj").string())).output, as_written));
  EXPECT_TRUE(has(run_shadelab("info " + quote((dir / "box.obj").string()) + " --up z").output, turned));
  shadelab::test::expect_clean_failure(run_shadelab("info --up q " + quote((dir / "box.obj").string())), "--up");
}

TEST(Info, ListsWarnings) {
  const auto r = run_shadelab("info " + quote(shadelab::test::data_path("models/missing_mtl.obj").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "warning: ")) << r.output;
  EXPECT_TRUE(has(r.output, "does_not_exist.mtl")) << r.output;
}

TEST(Info, BadFileIsOneLineAndExitTwo) {
  const fs::path dir = shadelab::test::output_dir();
  std::ofstream(dir / "broken.gltf") << "{ not json";
  for (const std::string& file : {(dir / "broken.gltf").string(), (dir / "missing.stl").string(), (dir / "x.txt").string()}) {
    const auto r = run_shadelab("info " + quote(file));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_TRUE(has(r.output, "shadelab info: ")) << r.output;
  }
}

}  // namespace
