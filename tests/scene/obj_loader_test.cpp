// tests/scene/obj_loader_test.cpp — .obj/.mtl models: n-gons, negative indices, one mesh per
// material, welding, smooth normals, MTL values, and what happens with broken files.
#include <algorithm>
#include <fstream>

#include "scene_test_helpers.hpp"
#include "shadelab/scene/load.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

using test::near_vec;

std::string model(const std::string& name) { return test::data_path("models/" + name).string(); }

std::size_t mesh_of_material(const ModelData& data, const std::string& name) {
  for (std::size_t i = 0; i < data.meshes.size(); ++i)
    if (data.materials[data.mesh_materials[i]].name == name) return i;
  ADD_FAILURE() << "no mesh with material " << name;
  return 0;
}

TEST(ObjLoader, QuadAndPentagonWithTwoMaterialsGiveTwoMeshes) {
  const ModelData data = load_model(model("ngons.obj"));
  EXPECT_TRUE(data.warnings.empty()) << data.warnings.front();
  ASSERT_EQ(data.meshes.size(), 2u);
  ASSERT_EQ(data.mesh_materials.size(), 2u);

  // The quad: 4 welded vertices (each corner's v/vt/vn triple used by both triangles), 2 triangles.
  const Mesh& quad = data.meshes[mesh_of_material(data, "red")];
  EXPECT_EQ(quad.vertex_count(), 4u);
  EXPECT_EQ(quad.triangle_count(), 2u);
  ASSERT_EQ(quad.uvs.size(), 4u);
  for (std::size_t v = 0; v < 4; ++v) {
    EXPECT_TRUE(near_vec(quad.normals[v], Vec3(0, 0, 1)));
    // The uvs were written equal to the positions' x, y.
    EXPECT_TRUE(near_vec(quad.uvs[v], Vec2(quad.positions[v])));
  }

  // The pentagon, given with negative (relative) indices: 5 vertices, 3 triangles, all facing +z.
  const Mesh& pentagon = data.meshes[mesh_of_material(data, "blue")];
  EXPECT_EQ(pentagon.vertex_count(), 5u);
  EXPECT_EQ(pentagon.triangle_count(), 3u);
  EXPECT_TRUE(pentagon.uvs.empty());  // the file gives it none
  for (std::size_t t = 0; t < pentagon.triangle_count(); ++t) EXPECT_TRUE(near_vec(face_normal(pentagon, t), Vec3(0, 0, 1)));
  // −5 is the fifth vertex from the end: (3, 0, 0).
  EXPECT_NE(std::find(pentagon.positions.begin(), pentagon.positions.end(), Vec3(3, 0, 0)), pentagon.positions.end());
  EXPECT_NE(std::find(pentagon.positions.begin(), pentagon.positions.end(), Vec3(3.5f, 2, 0)), pentagon.positions.end());
  // The triangulation covers the pentagon exactly: its shoelace area is 2.5.
  double area = 0.0;
  for (std::size_t t = 0; t < pentagon.triangle_count(); ++t) {
    const Vec3 a = pentagon.positions[pentagon.indices[3 * t]], b = pentagon.positions[pentagon.indices[3 * t + 1]],
               c = pentagon.positions[pentagon.indices[3 * t + 2]];
    area += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  EXPECT_NEAR(area, 2.5, 1e-5);
}

TEST(ObjLoader, MtlValuesAreLoaded) {
  const ModelData data = load_model(model("ngons.obj"));
  const auto find = [&](const std::string& name) {
    return *std::find_if(data.materials.begin(), data.materials.end(), [&](const Material& m) { return m.name == name; });
  };
  const Material red = find("red");
  const std::string textures = (test::data_path("models") / "textures").lexically_normal().string();
  EXPECT_TRUE(near_vec(red.front.ambient, Vec3(0.1f, 0, 0)));
  EXPECT_TRUE(near_vec(red.front.diffuse, Vec3(0.7f, 0.1f, 0.05f)));
  EXPECT_TRUE(near_vec(red.front.specular, Vec3(0.5f)));
  EXPECT_FLOAT_EQ(red.front.shininess, 64.0f);
  EXPECT_EQ(red.front.diffuse_map, textures + "/red.png");
  EXPECT_EQ(red.front.bump_map, textures + "/red_height.png");
  EXPECT_FLOAT_EQ(red.front.bump_scale, 0.25f);
  EXPECT_EQ(red.front.normal_map, textures + "/red_normal.png");
  EXPECT_EQ(red.back.diffuse_map, red.front.diffuse_map);
  const Material blue = find("blue");
  EXPECT_TRUE(near_vec(blue.front.diffuse, Vec3(0.1f, 0.2f, 0.9f)));
  EXPECT_TRUE(near_vec(blue.front.emission, Vec3(0.5f, 0.5f, 1.0f)));
  EXPECT_FLOAT_EQ(blue.front.shininess, 10.0f);
  EXPECT_TRUE(blue.front.diffuse_map.empty());
}

TEST(ObjLoader, MissingNormalsGetCreaseAngleNormals) {
  // An octahedron's faces meet at 109.5° (their normals 70.5° apart), beyond the 60° crease angle:
  // every face keeps its own flat normal, so each of the 6 corners splits into 4 vertices.
  const ModelData data = load_model(model("octahedron.obj"));
  ASSERT_EQ(data.meshes.size(), 1u);
  const Mesh& m = data.meshes[0];
  EXPECT_EQ(m.vertex_count(), 24u);
  EXPECT_EQ(m.triangle_count(), 8u);
  ASSERT_EQ(m.normals.size(), 24u);
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(near_vec(m.normals[m.indices[3 * t + k]], face_normal(m, t), 1e-6f));
  // With a crease angle past 109.5° (all four faces at a corner count) the area-weighted smooth normals
  // are the normalised positions.
  Mesh smooth;
  smooth.positions = m.positions;
  smooth.indices = m.indices;
  compute_crease_normals(smooth, 120.0f);
  for (std::size_t v = 0; v < smooth.vertex_count(); ++v) EXPECT_TRUE(near_vec(smooth.normals[v], smooth.positions[v], 1e-6f));
  // No .mtl: one default (OpenGL) material.
  ASSERT_EQ(data.materials.size(), 1u);
  EXPECT_TRUE(near_vec(data.materials[0].front.diffuse, Vec3(0.8f)));
}

TEST(ObjLoader, MissingMtlIsAWarningNotAFailure) {
  const ModelData data = load_model(model("missing_mtl.obj"));
  ASSERT_EQ(data.meshes.size(), 1u);
  EXPECT_EQ(data.meshes[0].triangle_count(), 1u);
  ASSERT_FALSE(data.warnings.empty());
  const bool names_mtl = std::any_of(data.warnings.begin(), data.warnings.end(),
                                     [](const std::string& w) { return w.find("does_not_exist.mtl") != std::string::npos; });
  EXPECT_TRUE(names_mtl);
  EXPECT_TRUE(near_vec(data.materials[data.mesh_materials[0]].front.diffuse, Vec3(0.8f)));
}

TEST(ObjLoader, IndexOutOfRangeIsAnError) {
  EXPECT_TRUE(test::throws_input_error([] { load_model(model("bad_index.obj")); }, "line 4", "does not exist"));
}

TEST(ObjLoader, FileWithoutTrianglesIsAnError) {
  EXPECT_TRUE(test::throws_input_error([] { load_model(model("no_faces.obj")); }, "", "no triangles"));
}

TEST(ObjLoader, MissingFileAndOtherFormats) {
  EXPECT_TRUE(test::throws_input_error([] { load_model(model("nope.obj")); }, "", "no such file"));
  EXPECT_TRUE(test::throws_input_error([] { load_model("x.glb"); }, "", "no such file"));
  EXPECT_TRUE(test::throws_input_error([] { load_model("x.stl"); }, "", "no such file"));
  EXPECT_TRUE(test::throws_input_error([] { load_model("x.fbx"); }, "", "expected a model file"));
}

TEST(ObjLoader, NonFinitePositionIsAnError) {
  const auto dir = test::output_dir();
  const std::string path = (dir / "nan.obj").string();
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 1e999 1 0\nf 1 2 3\n";
  EXPECT_TRUE(test::throws_input_error([&] { load_model(path); }, "", "not finite"));
}

}  // namespace
}  // namespace shadelab
