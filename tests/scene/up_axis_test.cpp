// tests/scene/up_axis_test.cpp — one rule for a model file's up axis wherever it is used: an STL file
// is +Z up and turned to our +Y up, every other format is +Y up, and "up" (scene files) or the
// ModelFraming's `up` (the command line's --up) overrides it. The renderer's model scene, a scene
// file's mesh object and `info`'s bounds agree.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "model_writers.hpp"
#include "scene_test_helpers.hpp"
#include "shadelab/core/error.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using test::near_vec;

// A box 1 along x, 2 along y and 3 along z, from the origin: each axis has its own extent.
Mesh box_1_2_3() {
  Mesh box = make_cube(1.0f);
  for (Vec3& p : box.positions) p = (p + Vec3(0.5f)) * Vec3(1.0f, 2.0f, 3.0f);
  return box;
}

// Turned +Z up → +Y up, (x, y, z) → (x, z, −y): the box spans x 0..1, y 0..3, z −2..0.
const Bounds kTurned{Vec3(0.0f, 0.0f, -2.0f), Vec3(1.0f, 3.0f, 0.0f)};
const Bounds kAsWritten{Vec3(0.0f), Vec3(1.0f, 2.0f, 3.0f)};

void expect_bounds(const Bounds& actual, const Bounds& expected) {
  EXPECT_TRUE(near_vec(actual.min, expected.min, 1e-6f)) << actual.min.x << " " << actual.min.y << " " << actual.min.z;
  EXPECT_TRUE(near_vec(actual.max, expected.max, 1e-6f)) << actual.max.x << " " << actual.max.y << " " << actual.max.z;
}

Scene scene_file_with(const fs::path& dir, const fs::path& mesh, const std::string& extra) {
  const fs::path path = dir / "scene.json";
  test::write_file(path, R"({"objects": [{"mesh": ")" + mesh.filename().string() + "\"" + extra + "}]}");
  return load_scene_file(path.string());
}

TEST(UpAxis, TheTurnTakesTheFilesZToOurY) {
  const Mat4 turn = up_axis_turn(UpAxis::z);
  EXPECT_EQ(Vec3(turn * Vec4(0, 0, 1, 0)), Vec3(0, 1, 0));
  EXPECT_EQ(Vec3(turn * Vec4(0, 1, 0, 0)), Vec3(0, 0, -1));
  EXPECT_EQ(Vec3(turn * Vec4(1, 0, 0, 0)), Vec3(1, 0, 0));
  EXPECT_EQ(up_axis_turn(UpAxis::y), Mat4(1.0f));
  EXPECT_EQ(up_axis_named("z"), UpAxis::z);
  EXPECT_EQ(up_axis_named("y"), UpAxis::y);
  EXPECT_EQ(up_axis_named("x"), std::nullopt);
}

TEST(UpAxis, AnStlFileIsTurnedTheSameWayEverywhere) {
  const fs::path dir = test::output_dir();
  const fs::path stl = dir / "box.stl";
  test::write_file(stl, test::to_stl_binary(box_1_2_3()));
  const ModelData model = load_model(stl.string());
  EXPECT_EQ(model_up_axis(model), UpAxis::z);

  expect_bounds(scene_from_model(stl.string()).bounds(), kTurned);  // `shadelab render box.stl`
  expect_bounds(scene_file_with(dir, stl, "").bounds(), kTurned);   // a scene file's "mesh"
  expect_bounds(model_stats(model).bounds, kTurned);                // `shadelab info box.stl`

  // Overridden to +Y up: the file's own coordinates, in all three.
  ModelFraming as_written;
  as_written.up = UpAxis::y;
  expect_bounds(scene_from_model(stl.string(), as_written).bounds(), kAsWritten);
  expect_bounds(scene_file_with(dir, stl, R"(, "up": "y")").bounds(), kAsWritten);
  expect_bounds(model_stats(model, UpAxis::y).bounds, kAsWritten);
}

TEST(UpAxis, OtherFormatsAreYUpUnlessTold) {
  const fs::path dir = test::output_dir();
  const fs::path obj = dir / "box.obj";
  test::write_file(obj, test::to_obj(box_1_2_3()));
  EXPECT_EQ(model_up_axis(load_model(obj.string())), UpAxis::y);
  expect_bounds(scene_from_model(obj.string()).bounds(), kAsWritten);
  expect_bounds(scene_file_with(dir, obj, "").bounds(), kAsWritten);
  ModelFraming z_up;
  z_up.up = UpAxis::z;
  expect_bounds(scene_from_model(obj.string(), z_up).bounds(), kTurned);
  expect_bounds(scene_file_with(dir, obj, R"(, "up": "z")").bounds(), kTurned);
  expect_bounds(model_stats(load_model(obj.string()), UpAxis::z).bounds, kTurned);
}

TEST(UpAxis, TheTurnComesBeforeTheObjectsTransform) {
  const fs::path dir = test::output_dir();
  const fs::path stl = dir / "box.stl";
  test::write_file(stl, test::to_stl_binary(box_1_2_3()));
  // P′ = T·turn·P: translated by +10 along our Y after the turn.
  const Scene s = scene_file_with(dir, stl, R"(, "transform": {"translate": [0, 10, 0]})");
  expect_bounds(s.bounds(), Bounds{kTurned.min + Vec3(0, 10, 0), kTurned.max + Vec3(0, 10, 0)});
}

TEST(UpAxis, ABadUpKeyNamesItsPath) {
  const fs::path dir = test::output_dir();
  const fs::path stl = dir / "box.stl";
  test::write_file(stl, test::to_stl_binary(box_1_2_3()));
  try {
    scene_file_with(dir, stl, R"(, "up": "x")");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("objects[0].up"), std::string::npos) << what;
    EXPECT_NE(what.find("expected one of y, z"), std::string::npos) << what;
  }
  // Only a mesh object has an up axis.
  test::write_file(dir / "primitive.json", R"({"objects": [{"primitive": "cube", "up": "z"}]})");
  EXPECT_THROW(load_scene_file((dir / "primitive.json").string()), InputError);
}

}  // namespace
}  // namespace shadelab
