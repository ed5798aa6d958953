// Round trips: a cube (24 vertices, face normals, uvs) written by the test in every model format,
// ASCII and binary, loads back to the same triangles, normals and texture coordinates.
#include <gtest/gtest.h>

#include "scene/model_writers.hpp"
#include "scene/scene_test_helpers.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

struct Check {
  bool normals = true, uvs = true;
};

// Loads `path` and compares its (one) mesh with `expected` as triangle sets.
void expect_same_triangles(const std::string& path, const Mesh& expected, Check check) {
  SCOPED_TRACE(path);
  const ModelData model = load_model(path);
  ASSERT_EQ(model.meshes.size(), 1u);
  const Mesh& got = model.meshes[0];
  ASSERT_EQ(got.triangle_count(), expected.triangle_count());
  EXPECT_EQ(got.uvs.empty(), !check.uvs);
  ASSERT_EQ(got.normals.size(), got.positions.size());
  const auto a = test::triangle_set(got), b = test::triangle_set(expected);
  for (std::size_t t = 0; t < a.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      ASSERT_TRUE(test::near_vec(a[t][k].position, b[t][k].position)) << "triangle " << t << " corner " << k;
      // Without normals in the file (STL) the 60° crease gives the cube its face normals back.
      EXPECT_TRUE(test::near_vec(a[t][k].normal, b[t][k].normal)) << "triangle " << t << " corner " << k;
      if (check.uvs) {
        EXPECT_TRUE(test::near_vec(a[t][k].uv, b[t][k].uv)) << "triangle " << t << " corner " << k;
      }
    }
}

class RoundTrip : public ::testing::Test {
 protected:
  Mesh cube = make_cube(2.0f);
  fs::path dir = test::output_dir();
};

TEST_F(RoundTrip, Obj) {
  test::write_file(dir / "cube.obj", test::to_obj(cube));
  expect_same_triangles((dir / "cube.obj").string(), cube, {});
}

TEST_F(RoundTrip, StlAscii) {
  test::write_file(dir / "cube.stl", test::to_stl_ascii(cube));
  expect_same_triangles((dir / "cube.stl").string(), cube, {.normals = true, .uvs = false});
}

TEST_F(RoundTrip, StlBinary) {
  const std::string bytes = test::to_stl_binary(cube);
  ASSERT_EQ(bytes.size(), 84u + 50u * 12u);
  test::write_file(dir / "cube.stl", bytes);
  expect_same_triangles((dir / "cube.stl").string(), cube, {.normals = true, .uvs = false});
}

TEST_F(RoundTrip, PlyAscii) {
  test::write_file(dir / "cube.ply", test::to_ply_ascii(cube));
  expect_same_triangles((dir / "cube.ply").string(), cube, {});
}

TEST_F(RoundTrip, PlyAsciiWithTextureUVNames) {
  test::write_file(dir / "cube.ply", test::to_ply_ascii(cube, "texture_u", "texture_v"));
  expect_same_triangles((dir / "cube.ply").string(), cube, {});
  test::write_file(dir / "cube_uv.ply", test::to_ply_ascii(cube, "u", "v"));
  expect_same_triangles((dir / "cube_uv.ply").string(), cube, {});
}

TEST_F(RoundTrip, PlyBinaryLittleEndian) {
  test::write_file(dir / "cube.ply", test::to_ply_binary(cube));
  expect_same_triangles((dir / "cube.ply").string(), cube, {});
}

TEST_F(RoundTrip, GltfWithSeparateBuffer) {
  const test::GltfParts g = test::to_gltf(cube, "cube.bin");
  test::write_file(dir / "cube.gltf", g.json);
  test::write_file(dir / "cube.bin", g.bin);
  expect_same_triangles((dir / "cube.gltf").string(), cube, {});
}

TEST_F(RoundTrip, Glb) {
  const test::GltfParts g = test::to_gltf(cube, "");
  test::write_file(dir / "cube.glb", test::to_glb(g.json, g.bin));
  expect_same_triangles((dir / "cube.glb").string(), cube, {});
}

TEST_F(RoundTrip, EveryFormatFramesAndLightsTheSameWay) {
  // scene_from_model takes every format: framed, lit by the default rig (none of these bring lights).
  test::write_file(dir / "cube.obj", test::to_obj(cube));
  test::write_file(dir / "cube.stl", test::to_stl_binary(cube));
  test::write_file(dir / "cube.ply", test::to_ply_binary(cube));
  const test::GltfParts g = test::to_gltf(cube, "");
  test::write_file(dir / "cube.glb", test::to_glb(g.json, g.bin));
  const Scene reference = load_any((dir / "cube.obj").string());
  for (const char* name : {"cube.stl", "cube.ply", "cube.glb"}) {
    const Scene s = load_any((dir / name).string());
    EXPECT_EQ(s.lights.size(), 3u) << name;
    EXPECT_EQ(s.triangle_count(), 12u) << name;
    EXPECT_TRUE(test::near_vec(s.camera.eye, reference.camera.eye, 1e-5f)) << name;
  }
}

}  // namespace
}  // namespace shadelab
