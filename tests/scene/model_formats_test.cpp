// The crease-angle normal generator, and STL/PLY/OBJ specifics: vertex colours, forged element
// counts refused before a byte is allocated for them, several objects kept apart.
#include <gtest/gtest.h>

#include <set>

#include "scene/model_writers.hpp"
#include "scene/scene_test_helpers.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using test::near_vec;

// A cube as a file without normals would give it: 8 shared corners, 12 triangles.
Mesh welded_cube() {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  m.indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  return m;
}

TEST(CreaseNormals, CubeCornersSplitIntoThreeNormals) {
  Mesh cube = welded_cube();
  compute_crease_normals(cube);
  EXPECT_EQ(cube.vertex_count(), 24u);
  EXPECT_EQ(cube.triangle_count(), 12u);
  for (std::size_t t = 0; t < cube.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(near_vec(cube.normals[cube.indices[3 * t + static_cast<std::size_t>(k)]], face_normal(cube, t), 1e-6f));
  // Each corner position carries exactly three distinct normals.
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    std::set<std::tuple<float, float, float>> normals;
    for (std::size_t v = 0; v < cube.vertex_count(); ++v)
      if (cube.positions[v] == corner) normals.emplace(cube.normals[v].x, cube.normals[v].y, cube.normals[v].z);
    EXPECT_EQ(normals.size(), 3u) << "corner " << i;
  }
}

TEST(CreaseNormals, FineSphereStaysSmooth) {
  Mesh sphere = make_sphere(1.0f, 64, 32);
  // The vertices a triangle uses (the seam column's south pole and column 0's north pole are used
  // by none: their pole triangles collapse).
  const std::size_t vertices = std::set<std::uint32_t>(sphere.indices.begin(), sphere.indices.end()).size();
  EXPECT_EQ(vertices, sphere.vertex_count() - 2);
  sphere.normals.clear();
  compute_crease_normals(sphere);
  EXPECT_EQ(sphere.vertex_count(), vertices) << "no vertex of a fine sphere is split";
  for (std::size_t v = 0; v < sphere.vertex_count(); ++v)
    EXPECT_GT(glm::dot(sphere.normals[v], glm::normalize(sphere.positions[v])), 0.998f) << v;
}

TEST(CreaseNormals, TheAngleDecides) {
  Mesh cube = welded_cube();
  compute_crease_normals(cube, 100.0f);  // 90° edges are below the crease now: all smooth
  EXPECT_EQ(cube.vertex_count(), 8u);
  // Area-weighted over an uneven fan of triangles: near, not exactly, the diagonal.
  for (std::size_t v = 0; v < 8; ++v) EXPECT_GT(glm::dot(cube.normals[v], glm::normalize(cube.positions[v])), 0.9f) << v;
}

TEST(StlLoader, BinaryCountThatDoesNotFitTheFileIsRefused) {
  const fs::path dir = test::output_dir();
  std::string bytes = test::to_stl_binary(make_cube(2.0f));
  bytes[80] = '\xff';  // 12 triangles become 255: 84 + 50·255 bytes would be needed
  test::write_file(dir / "forged.stl", bytes);
  EXPECT_TRUE(test::throws_input_error([&] { load_model((dir / "forged.stl").string()); }, "", "declares 255 triangles"));
  test::write_file(dir / "short.stl", "abc");
  EXPECT_TRUE(test::throws_input_error([&] { load_model((dir / "short.stl").string()); }, "", "too short"));
  test::write_file(dir / "empty.stl", "");
  EXPECT_TRUE(test::throws_input_error([&] { load_model((dir / "empty.stl").string()); }, "", "empty"));
}

TEST(PlyLoader, ForgedCountIsRefusedAndColoursAreDecoded) {
  const fs::path dir = test::output_dir();
  test::write_file(dir / "forged.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                                       "property float y\nproperty float z\nend_header\n");
  EXPECT_TRUE(test::throws_input_error([&] { load_model((dir / "forged.ply").string()); }, "", "truncated"));
  test::write_file(dir / "colours.ply",
                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
                   "property list uchar int vertex_indices\nend_header\n"
                   "0 0 0 255 0 0\n1 0 0 0 128 0\n0 1 0 0 0 64\n3 0 1 2\n");
  const ModelData model = load_model((dir / "colours.ply").string());
  ASSERT_EQ(model.meshes.size(), 1u);
  const Mesh& m = model.meshes[0];
  ASSERT_EQ(m.colors.size(), m.positions.size());
  for (std::size_t v = 0; v < 3; ++v) {  // uchar / 255, then sRGB decoded to linear
    const Vec3 p = m.positions[v];
    const Vec3 expected = p == Vec3(0, 0, 0) ? Vec3(1, 0, 0)
                          : p == Vec3(1, 0, 0) ? Vec3(0, srgb_to_linear(128 / 255.0f), 0)
                                                : Vec3(0, 0, srgb_to_linear(64 / 255.0f));
    EXPECT_TRUE(near_vec(m.colors[v], expected, 1e-6f)) << v;
  }
  EXPECT_TRUE(near_vec(m.normals[0], Vec3(0, 0, 1), 1e-6f)) << "no normals in the file: computed";
}

TEST(ObjLoader, ObjectsAndGroupsStayApartAndNegativeIndicesWork) {
  const fs::path dir = test::output_dir();
  test::write_file(dir / "two.obj",
                   "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
                   "g second\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nf 4 5 6 7\n");
  const ModelData model = load_model((dir / "two.obj").string());
  ASSERT_EQ(model.meshes.size(), 2u);
  EXPECT_EQ(model.meshes[0].triangle_count() + model.meshes[1].triangle_count(), 3u);  // the quad is triangulated
  EXPECT_NE(model.mesh_names[0], model.mesh_names[1]);
}

TEST(ObjLoader, BrokenMtlIsAWarningAndADefaultMaterial) {
  const fs::path dir = test::output_dir();
  // The .mtl lacks the material the .obj uses.
  test::write_file(dir / "broken.mtl", "newmtl red\nKd 1 0 0\n");
  test::write_file(dir / "broken.obj", "mtllib broken.mtl\nusemtl blue\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const ModelData model = load_model((dir / "broken.obj").string());
  ASSERT_EQ(model.meshes.size(), 1u);
  EXPECT_FALSE(model.warnings.empty());
  EXPECT_TRUE(near_vec(model.materials[model.mesh_materials[0]].front.diffuse, Vec3(0.8f)));
}

TEST(ModelLoad, UnknownExtensionAndZeroAreaAreClearErrors) {
  const fs::path dir = test::output_dir();
  test::write_file(dir / "line.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n");
  EXPECT_TRUE(test::throws_input_error([&] { load_model((dir / "line.obj").string()); }, "", "zero area"));
  EXPECT_TRUE(test::throws_input_error([&] { load_model((dir / "x.fbx").string()); }, "", "expected a model file"));
  test::write_file(dir / "utf16.obj", std::string("\xff\xfev\0 \0", 6));
  EXPECT_TRUE(test::throws_input_error([&] { load_model((dir / "utf16.obj").string()); }, "", "UTF-16"));
}

}  // namespace
}  // namespace shadelab
