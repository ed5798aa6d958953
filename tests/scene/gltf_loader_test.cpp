// glTF 2.0 specifics: node transforms composed and baked by hand-checkable math, cameras, the
// KHR_lights_punctual lights and their units, the metallic-roughness → Phong mapping, vertex
// colours, non-indexed and strip primitives, and broken accessors as InputError (never a crash).
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "scene/model_writers.hpp"
#include "scene/scene_test_helpers.hpp"
#include "shadelab/scene/load.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using test::near_vec;

// Accumulates a buffer and its bufferViews and accessors, and writes the .gltf + .bin pair.
struct GltfBuilder {
  std::string bin;
  std::vector<std::string> views, accessors;

  int add(const std::string& bytes, std::size_t count, int component_type, const char* type, bool normalized = false) {
    while (bin.size() % 4) bin += '\0';
    views.push_back(fmt::format(R"({{"buffer": 0, "byteOffset": {}, "byteLength": {}}})", bin.size(), bytes.size()));
    bin += bytes;
    accessors.push_back(fmt::format(R"({{"bufferView": {}, "componentType": {}, "count": {}, "type": "{}"{}}})",
                                    views.size() - 1, component_type, count, type, normalized ? R"(, "normalized": true)" : ""));
    return static_cast<int>(accessors.size() - 1);
  }
  int floats(const std::vector<float>& v, int components, const char* type) {
    std::string bytes;
    for (float f : v) test::append(bytes, f);
    return add(bytes, v.size() / static_cast<std::size_t>(components), 5126, type);
  }
  int indices(const std::vector<std::uint16_t>& v) {
    std::string bytes;
    for (std::uint16_t i : v) test::append(bytes, i);
    return add(bytes, v.size(), 5123, "SCALAR");
  }
  // `rest` is the JSON members besides the buffers (scenes, nodes, meshes, ...).
  std::string write(const fs::path& dir, const std::string& name, const std::string& rest) {
    std::string json = R"({"asset": {"version": "2.0"}, )" + rest;
    json += fmt::format(R"(, "buffers": [{{"uri": "{}.bin", "byteLength": {}}}], "bufferViews": [{}], "accessors": [{}]}})",
                        name, bin.size(), fmt::join(views, ", "), fmt::join(accessors, ", "));
    test::write_file(dir / (name + ".bin"), bin);
    test::write_file(dir / (name + ".gltf"), json);
    return (dir / (name + ".gltf")).string();
  }
};

const std::vector<float> kTriangle = {1, 0, 0, 0, 1, 0, 0, 0, 1};

TEST(GltfLoader, NodeHierarchyIsComposedAndBakedIntoWorldSpace) {
  GltfBuilder b;
  const float n = 1.0f / std::sqrt(3.0f);
  const int pos = b.floats(kTriangle, 3, "VEC3"), nor = b.floats({n, n, n, n, n, n, n, n, n}, 3, "VEC3");
  const float h = std::sqrt(0.5f);  // a quarter turn about +Y: (x, y, z) -> (z, y, -x)
  const std::string path = b.write(test::output_dir(), "tree", fmt::format(
      R"("scenes": [{{"nodes": [0]}}], "nodes": [{{"translation": [1, 2, 3], "rotation": [0, {0}, 0, {0}], "children": [1]}},
          {{"scale": [2, 2, 2], "mesh": 0}}],
         "meshes": [{{"primitives": [{{"attributes": {{"POSITION": {1}, "NORMAL": {2}}}}}]}}])", h, pos, nor));
  const ModelData model = load_model(path);
  ASSERT_EQ(model.meshes.size(), 1u);
  const Mesh& m = model.meshes[0];
  ASSERT_EQ(m.triangle_count(), 1u);
  // T·R·S·p: S doubles, R maps (x, y, z) to (z, y, -x), T adds (1, 2, 3).
  EXPECT_TRUE(near_vec(m.positions[m.indices[0]], Vec3(1, 2, 1), 1e-5f));
  EXPECT_TRUE(near_vec(m.positions[m.indices[1]], Vec3(1, 4, 3), 1e-5f));
  EXPECT_TRUE(near_vec(m.positions[m.indices[2]], Vec3(3, 2, 3), 1e-5f));
  // Normals by the inverse transpose: the uniform scale drops out, the rotation stays.
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(near_vec(m.normals[m.indices[static_cast<std::size_t>(k)]], Vec3(n, n, -n), 1e-5f));
  const ModelStats stats = model_stats(model);
  EXPECT_TRUE(near_vec(stats.bounds.min, Vec3(1, 2, 1), 1e-5f));
  EXPECT_TRUE(near_vec(stats.bounds.max, Vec3(3, 4, 3), 1e-5f));
}

TEST(GltfLoader, MirroringNodeKeepsCounterClockwiseFront) {
  GltfBuilder b;
  const int pos = b.floats(kTriangle, 3, "VEC3");
  const std::string path = b.write(test::output_dir(), "mirror", fmt::format(
      R"("scenes": [{{"nodes": [0]}}], "nodes": [{{"scale": [-1, 1, 1], "mesh": 0}}],
         "meshes": [{{"primitives": [{{"attributes": {{"POSITION": {}}}}}]}}])", pos));
  const ModelData model = load_model(path);
  const Mesh& m = model.meshes[0];
  // The mirrored triangle's face normal still points away from the origin, as the original's did.
  EXPECT_GT(glm::dot(face_normal(m, 0), Vec3(-1, 1, 1)), 0.0f);
}

TEST(GltfLoader, CameraTakesItsNodePlacement) {
  GltfBuilder b;
  const int pos = b.floats(kTriangle, 3, "VEC3");
  const std::string path = b.write(test::output_dir(), "camera", fmt::format(
      R"("scenes": [{{"nodes": [0, 1, 2]}}], "nodes": [{{"mesh": 0}}, {{"camera": 0, "translation": [0, 0, 10]}},
          {{"camera": 1, "translation": [5, 0, 0], "rotation": [0, 0.70710678, 0, 0.70710678]}}],
         "cameras": [{{"type": "perspective", "perspective": {{"yfov": 0.5, "znear": 0.25, "zfar": 50}}}},
                     {{"type": "orthographic", "orthographic": {{"xmag": 3, "ymag": 2, "znear": 0.1, "zfar": 20}}}}],
         "meshes": [{{"primitives": [{{"attributes": {{"POSITION": {}}}}}]}}])", pos));
  const ModelData model = load_model(path);
  ASSERT_EQ(model.cameras.size(), 2u);
  const Camera& c = model.cameras[0].camera;
  EXPECT_TRUE(near_vec(c.eye, Vec3(0, 0, 10)));
  EXPECT_TRUE(near_vec(c.forward(), Vec3(0, 0, -1), 1e-6f));
  EXPECT_TRUE(near_vec(c.up, Vec3(0, 1, 0), 1e-6f));
  EXPECT_NEAR(c.fov_y, 0.5f * 180.0f / kPi, 1e-4f);
  EXPECT_FLOAT_EQ(c.near, 0.25f);
  EXPECT_FLOAT_EQ(c.far, 50.0f);
  // A quarter turn about +Y turns the view from −Z to −X.
  const Camera& o = model.cameras[1].camera;
  EXPECT_TRUE(o.orthographic());
  EXPECT_FLOAT_EQ(o.height, 4.0f);
  EXPECT_TRUE(near_vec(o.eye, Vec3(5, 0, 0), 1e-6f));
  EXPECT_TRUE(near_vec(o.forward(), Vec3(-1, 0, 0), 1e-5f));
}

TEST(GltfLoader, PunctualLightsAndTheirUnits) {
  GltfBuilder b;
  const int pos = b.floats(kTriangle, 3, "VEC3");
  const float h = std::sqrt(0.5f);  // −90° about +X: the node's −Z points down
  const std::string path = b.write(test::output_dir(), "lights", fmt::format(
      R"("extensionsUsed": ["KHR_lights_punctual"],
         "extensions": {{"KHR_lights_punctual": {{"lights": [
            {{"type": "point", "intensity": 10, "color": [1, 0.5, 0.25]}},
            {{"type": "spot", "intensity": 2, "spot": {{"innerConeAngle": 0.2, "outerConeAngle": 0.6}}}},
            {{"type": "directional", "intensity": 3}}]}}}},
         "scenes": [{{"nodes": [0, 1, 2, 3]}}],
         "nodes": [{{"mesh": 0}},
                   {{"translation": [0, 5, 0], "extensions": {{"KHR_lights_punctual": {{"light": 0}}}}}},
                   {{"translation": [1, 4, 0], "rotation": [-{0}, 0, 0, {0}], "extensions": {{"KHR_lights_punctual": {{"light": 1}}}}}},
                   {{"rotation": [-{0}, 0, 0, {0}], "extensions": {{"KHR_lights_punctual": {{"light": 2}}}}}}],
         "meshes": [{{"primitives": [{{"attributes": {{"POSITION": {1}}}}}]}}])", h, pos));
  const ModelData model = load_model(path);
  ASSERT_EQ(model.lights.size(), 3u);
  const auto& point = std::get<PointLight>(model.lights[0].source);
  EXPECT_TRUE(near_vec(point.position, Vec3(0, 5, 0)));
  EXPECT_NEAR(point.power, 4.0f * kPi * 10.0f, 1e-4f);  // Φ = 4π·I, 1 cd read as 1 W/sr
  EXPECT_TRUE(near_vec(point.color, Vec3(1, 0.5f, 0.25f)));
  const auto& spot = std::get<SpotLight>(model.lights[1].source);
  EXPECT_TRUE(near_vec(spot.position, Vec3(1, 4, 0), 1e-6f));
  EXPECT_TRUE(near_vec(spot.direction, Vec3(0, -1, 0), 1e-6f));
  EXPECT_NEAR(spot.power, 8.0f * kPi, 1e-4f);
  EXPECT_NEAR(spot.cutoff, 0.6f * 180.0f / kPi, 1e-4f);
  // Half intensity halfway between the cone angles: cos(0.4)^e = 1/2.
  EXPECT_NEAR(std::pow(std::cos(0.4f), spot.exponent), 0.5f, 1e-4f);
  const auto& sun = std::get<DirectionalLight>(model.lights[2].source);
  EXPECT_TRUE(near_vec(sun.direction, Vec3(0, -1, 0), 1e-6f));
  EXPECT_FLOAT_EQ(sun.intensity, 3.0f);  // 1 lx read as 1 W/m²

  // A scene made from the file uses its lights (not the default rig)...
  const Scene scene = scene_from_model(path);
  EXPECT_EQ(scene.lights.size(), 3u);
}

TEST(GltfLoader, LightsTooDimForTheModelAreScaledWithAWarning) {
  GltfBuilder b;
  const int pos = b.floats(kTriangle, 3, "VEC3");
  const std::string path = b.write(test::output_dir(), "dim", fmt::format(
      R"("extensions": {{"KHR_lights_punctual": {{"lights": [{{"type": "point", "intensity": 0.001}}]}}}},
         "scenes": [{{"nodes": [0, 1]}}],
         "nodes": [{{"mesh": 0}}, {{"translation": [0, 0, 3], "extensions": {{"KHR_lights_punctual": {{"light": 0}}}}}}],
         "meshes": [{{"primitives": [{{"attributes": {{"POSITION": {}}}}}]}}])", pos));
  const Scene scene = scene_from_model(path);
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_GT(std::get<PointLight>(scene.lights[0].source).power, 1.0f);
  const bool warned = std::any_of(scene.warnings.begin(), scene.warnings.end(),
                                  [](const std::string& w) { return w.find("scaled by") != std::string::npos; });
  EXPECT_TRUE(warned);
}

TEST(GltfLoader, MetallicRoughnessMapsOntoPhong) {
  GltfBuilder b;
  const int pos = b.floats(kTriangle, 3, "VEC3");
  const std::string path = b.write(test::output_dir(), "material", fmt::format(
      R"("scenes": [{{"nodes": [0]}}], "nodes": [{{"mesh": 0}}],
         "materials": [{{"name": "half", "doubleSided": true, "emissiveFactor": [0.1, 0.2, 0.3],
                         "pbrMetallicRoughness": {{"baseColorFactor": [0.5, 0.25, 1.0, 1.0], "metallicFactor": 0.5,
                                                   "roughnessFactor": 0.5}}}},
                       {{"name": "defaults"}}],
         "meshes": [{{"primitives": [{{"attributes": {{"POSITION": {0}}}, "material": 0}},
                                     {{"attributes": {{"POSITION": {0}}}, "material": 1}},
                                     {{"attributes": {{"POSITION": {0}}}}}]}}])", pos));
  const ModelData model = load_model(path);
  ASSERT_EQ(model.meshes.size(), 3u);
  const SurfaceMaterial& s = model.materials[model.mesh_materials[0]].front;
  EXPECT_EQ(model.materials[model.mesh_materials[0]].name, "half");
  EXPECT_TRUE(near_vec(s.diffuse, Vec3(0.25f, 0.125f, 0.5f)));          // b·(1 − m)
  EXPECT_TRUE(near_vec(s.specular, Vec3(0.27f, 0.145f, 0.52f), 1e-6f));  // mix(0.04, b, m)
  EXPECT_NEAR(s.shininess, 30.0f, 1e-3f);                               // α = r² = 0.25, n = 2/α² − 2
  EXPECT_TRUE(near_vec(s.ambient, Vec3(0.5f, 0.25f, 1.0f)));
  EXPECT_TRUE(near_vec(s.emission, Vec3(0.1f, 0.2f, 0.3f), 1e-6f));
  EXPECT_TRUE(model.two_sided);
  // The glTF defaults (white, metallic 1, roughness 1): a rough white metal.
  const SurfaceMaterial& d = model.materials[model.mesh_materials[1]].front;
  EXPECT_TRUE(near_vec(d.diffuse, Vec3(0.0f)));
  EXPECT_TRUE(near_vec(d.specular, Vec3(1.0f)));
  EXPECT_FLOAT_EQ(d.shininess, 1.0f);
  // No material: our default one.
  EXPECT_EQ(model.materials[model.mesh_materials[2]].name, "default");
}

TEST(GltfLoader, VertexColoursNonIndexedAndStripPrimitives) {
  GltfBuilder b;
  // Two triangles without indices, and COLOR_0 as normalised unsigned bytes (RGBA).
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, 3, "VEC3");
  std::string rgba;
  for (int v = 0; v < 6; ++v) rgba += std::string{'\xff', '\x33', '\x00', '\xff'};
  const int col = b.add(rgba, 6, 5121, "VEC4", true);
  const int strip = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, 3, "VEC3");
  const int float_col = b.floats({0.5f, 0.25f, 1, 0.5f, 0.25f, 1, 0.5f, 0.25f, 1, 0.5f, 0.25f, 1}, 3, "VEC3");
  const std::string path = b.write(test::output_dir(), "colours", fmt::format(
      R"("scenes": [{{"nodes": [0]}}], "nodes": [{{"mesh": 0}}],
         "meshes": [{{"primitives": [{{"attributes": {{"POSITION": {}, "COLOR_0": {}}}}},
                                     {{"attributes": {{"POSITION": {}, "COLOR_0": {}}}, "mode": 5}}]}}])",
      pos, col, strip, float_col));
  const ModelData model = load_model(path);
  ASSERT_EQ(model.meshes.size(), 2u);
  const Mesh& list = model.meshes[0];
  EXPECT_EQ(list.triangle_count(), 2u);
  ASSERT_EQ(list.colors.size(), list.positions.size());
  for (Vec3 c : list.colors) EXPECT_TRUE(near_vec(c, Vec3(1.0f, 0.2f, 0.0f), 1e-6f));  // linear, /255
  const Mesh& s = model.meshes[1];
  ASSERT_EQ(s.triangle_count(), 2u);
  for (std::size_t t = 0; t < 2; ++t) EXPECT_GT(face_normal(s, t).z, 0.99f) << "strip triangles keep the front winding";
  for (Vec3 c : s.colors) EXPECT_TRUE(near_vec(c, Vec3(0.5f, 0.25f, 1.0f)));
}

TEST(GltfLoader, BrokenAccessorsAreInputErrors) {
  const fs::path dir = test::output_dir();
  {  // An accessor claiming more elements than its bufferView holds.
    GltfBuilder b;
    b.floats(kTriangle, 3, "VEC3");
    b.accessors[0] = R"({"bufferView": 0, "componentType": 5126, "count": 1000, "type": "VEC3"})";
    const std::string path = b.write(dir, "overrun", R"("scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}])");
    EXPECT_TRUE(test::throws_input_error([&] { load_model(path); }, "meshes[0].primitives[0].POSITION (accessor 0)",
                                         "need 12000 bytes, but bufferView 0 has 36"));
  }
  {  // An index past the last vertex.
    GltfBuilder b;
    const int pos = b.floats(kTriangle, 3, "VEC3");
    const int idx = b.indices({0, 1, 7});
    const std::string path = b.write(dir, "bad_index", fmt::format(R"("scenes": [{{"nodes": [0]}}], "nodes": [{{"mesh": 0}}],
        "meshes": [{{"primitives": [{{"attributes": {{"POSITION": {}}}, "indices": {}}}]}}])", pos, idx));
    EXPECT_TRUE(test::throws_input_error([&] { load_model(path); }, "meshes[0].primitives[0].indices", "index 7"));
  }
  {  // A reference to an accessor that does not exist, and a bufferView past its buffer.
    GltfBuilder b;
    b.floats(kTriangle, 3, "VEC3");
    const std::string path = b.write(dir, "no_accessor", R"("scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 9}}]}])");
    EXPECT_TRUE(test::throws_input_error([&] { load_model(path); }, "meshes[0].primitives[0].POSITION", "accessor 9 does not exist"));
  }
  {  // Not JSON at all.
    test::write_file(dir / "garbage.gltf", "{ this is not json");
    EXPECT_TRUE(test::throws_input_error([&] { load_model((dir / "garbage.gltf").string()); }, "", "invalid glTF"));
    test::write_file(dir / "garbage.glb", "glTF\x02\0\0\0 short");
    EXPECT_TRUE(test::throws_input_error([&] { load_model((dir / "garbage.glb").string()); }, "", "invalid glTF"));
  }
}

TEST(GltfLoader, PointsAndLinesAloneAreNoTriangles) {
  GltfBuilder b;
  const int pos = b.floats(kTriangle, 3, "VEC3");
  const std::string path = b.write(test::output_dir(), "points", fmt::format(R"("scenes": [{{"nodes": [0]}}], "nodes": [{{"mesh": 0}}],
      "meshes": [{{"primitives": [{{"attributes": {{"POSITION": {}}}, "mode": 0}}]}}])", pos));
  EXPECT_TRUE(test::throws_input_error([&] { load_model(path); }, "", "no triangles"));
}

TEST(GltfLoader, EmbeddedImagesOfAGlbAreDecoded) {
  const std::string path = "/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb";
  if (!fs::exists(path)) GTEST_SKIP() << "assimp-testmodels is not installed";
  const ModelData model = load_model(path);
  ASSERT_EQ(model.textures.size(), 1u);
  EXPECT_EQ(model.textures[0], "embedded:0");
  ASSERT_EQ(model.embedded_textures.size(), 1u);
  EXPECT_GT(model.embedded_textures[0].width, 0);
  EXPECT_EQ(model.materials[model.mesh_materials[0]].front.diffuse_map, "embedded:0");
}

}  // namespace
}  // namespace shadelab
