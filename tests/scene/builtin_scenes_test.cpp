// tests/scene/builtin_scenes_test.cpp — the built-in scenes, frame_camera, scene_from_model and
// load_any: everything builds, is lit, is in view, and is exposed sensibly for the radiometric models.
#include <algorithm>
#include <fstream>
#include <variant>

#include "scene_test_helpers.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/scene/load.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

// Where a world point lands: NDC x, y and the eye-space depth.
struct Projected {
  Vec3 ndc;
  float depth;
};
Projected project(const Scene& scene, Vec3 p) {
  const Camera& c = scene.camera;
  const float aspect = static_cast<float>(scene.settings.width) / static_cast<float>(scene.settings.height);
  const Vec4 eye = c.view() * Vec4(p, 1.0f);
  const Vec4 clip = c.projection(aspect) * eye;
  return {Vec3(clip) / clip.w, -eye.z};
}

bool in_view(const Scene& scene, Vec3 p) {
  const Projected q = project(scene, p);
  return std::abs(q.ndc.x) <= 1.0f && std::abs(q.ndc.y) <= 1.0f && q.depth > scene.camera.near && q.depth < scene.camera.far;
}

// A plane primitive (every normal +Y in model space): walls and floors may run out of the picture.
bool is_plane(const Mesh& m) {
  return std::all_of(m.normals.begin(), m.normals.end(), [](Vec3 n) { return n == Vec3(0, 1, 0); });
}

// L = ρa·A + Σ (ρd/π)·max(N·L, 0)·Φ/(4πd²)·spot over the point and spot lights, largest channel, with
// spot = (cos α)^exponent inside the cone.
float lambert_radiance(const Scene& scene, Vec3 p, Vec3 n, const SurfaceMaterial& m) {
  Vec3 l = m.ambient * scene.settings.ambient;
  for (const Light& light : scene.lights) {
    if (!light.enabled) continue;
    if (const auto* point = std::get_if<PointLight>(&light.source)) {
      const Vec3 to_light = point->position - p;
      const float d2 = glm::dot(to_light, to_light);
      const float cos_theta = std::max(glm::dot(n, glm::normalize(to_light)), 0.0f);
      l += (m.diffuse / kPi) * cos_theta * point->power * point->color / (4.0f * kPi * d2);
    } else if (const auto* spot = std::get_if<SpotLight>(&light.source)) {
      const Vec3 to_light = spot->position - p;
      const float d2 = glm::dot(to_light, to_light);
      const float cos_theta = std::max(glm::dot(n, glm::normalize(to_light)), 0.0f);
      const float cos_alpha = glm::dot(-glm::normalize(to_light), glm::normalize(spot->direction));
      if (cos_alpha < std::cos(spot->cutoff * kPi / 180.0f)) continue;
      const float falloff = std::pow(std::max(cos_alpha, 0.0f), spot->exponent);
      l += (m.diffuse / kPi) * cos_theta * falloff * spot->power * spot->color / (4.0f * kPi * d2);
    }
  }
  return max_component(l);
}

// The diffuse radiance of every vertex the camera sees the front of (emitters left out), sorted.
std::vector<float> visible_radiances(const Scene& scene) {
  std::vector<float> radiances;
  for (const Object& o : scene.objects) {
    const Mesh& mesh = scene.meshes[o.mesh];
    const SurfaceMaterial& m = scene.materials[o.material].front;
    if (m.emission != Vec3(0.0f)) continue;
    const Mat3 nm = normal_matrix(o.transform);
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
      const Vec3 p = transform_point(o.transform, mesh.positions[v]);
      const Vec3 n = glm::normalize(nm * mesh.normals[v]);
      if (glm::dot(n, scene.camera.eye - p) <= 0.0f || !in_view(scene, p)) continue;
      radiances.push_back(lambert_radiance(scene, p, n, m));
    }
  }
  std::sort(radiances.begin(), radiances.end());
  return radiances;
}

float percentile(const std::vector<float>& sorted, double q) {
  return sorted.empty() ? 0.0f : sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1))];
}

// Well exposed for sRGB: the typical visible point is mid-grey to bright (0.1–0.8 linear), the
// brightest tenth reaches near white, and few points are far over it (the Cornell box's ceiling
// around its lamp is, as in a photograph: inverse-square at 5 cm).
::testing::AssertionResult well_exposed(const Scene& scene) {
  const std::vector<float> r = visible_radiances(scene);
  const float median = percentile(r, 0.5), p90 = percentile(r, 0.9), p99 = percentile(r, 0.99);
  if (median > 0.1f && median < 0.8f && p90 > 0.35f && p99 < 5.0f) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << scene.name << ": median " << median << ", 90th percentile " << p90
                                       << ", 99th percentile " << p99;
}

class BuiltinScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinScene, BuildsLitAndInView) {
  const Scene scene = make_builtin_scene(GetParam());
  EXPECT_EQ(scene.name, GetParam());
  EXPECT_FALSE(builtin_scene_description(GetParam()).empty());
  EXPECT_EQ(scene.settings.width, 800);
  EXPECT_EQ(scene.settings.height, 600);
  EXPECT_FALSE(scene.lights.empty());
  ASSERT_FALSE(scene.objects.empty());
  const Bounds b = scene.bounds();
  ASSERT_FALSE(b.empty());
  EXPECT_TRUE(is_finite(b.min) && is_finite(b.max));
  for (const Object& o : scene.objects) {
    ASSERT_LT(o.mesh, scene.meshes.size());
    ASSERT_LT(o.material, scene.materials.size());
    const Mesh& mesh = scene.meshes[o.mesh];
    ASSERT_EQ(mesh.normals.size(), mesh.vertex_count());
    if (is_plane(mesh)) {
      Bounds local;
      for (const Vec3& p : mesh.positions) local.extend(p);
      EXPECT_TRUE(in_view(scene, transform_point(o.transform, local.center()))) << "plane centre out of view";
    } else {
      for (const Vec3& p : mesh.positions)
        ASSERT_TRUE(in_view(scene, transform_point(o.transform, p))) << "vertex out of view in mesh " << o.mesh;
    }
  }
  EXPECT_TRUE(well_exposed(scene));
}

INSTANTIATE_TEST_SUITE_P(All, BuiltinScene, ::testing::Values("showcase", "cornell", "spheres"));

TEST(BuiltinScenes, NamesAndLookup) {
  EXPECT_EQ(builtin_scene_names(), (std::vector<std::string>{"showcase", "cornell", "spheres"}));
  EXPECT_TRUE(is_builtin_scene("cornell"));
  EXPECT_FALSE(is_builtin_scene("Cornell"));
  EXPECT_TRUE(test::throws_input_error([] { make_builtin_scene("teapot"); }, "", "expected one of showcase, cornell, spheres"));
}

TEST(BuiltinScenes, CornellHasFiveWallsTwoBlocksAndAnEmissivePanelUnderTheCeiling) {
  const Scene scene = make_builtin_scene("cornell");
  int walls = 0, blocks = 0, panels = 0;
  for (const Object& o : scene.objects) {
    const Mesh& mesh = scene.meshes[o.mesh];
    const bool emissive = scene.materials[o.material].front.emission != Vec3(0.0f);
    if (emissive) {
      ++panels;
      for (const Vec3& p : mesh.positions) {
        const Vec3 w = transform_point(o.transform, p);
        EXPECT_GT(w.y, 1.9f);
        EXPECT_LT(w.y, 2.0f);  // below the ceiling
      }
      // Facing down, into the room.
      EXPECT_TRUE(test::near_vec(glm::normalize(normal_matrix(o.transform) * mesh.normals[0]), Vec3(0, -1, 0), 1e-6f));
    } else if (is_plane(mesh)) {
      ++walls;
    } else {
      ++blocks;
    }
  }
  EXPECT_EQ(walls, 5);
  EXPECT_EQ(blocks, 2);
  EXPECT_EQ(panels, 1);
  // One light for the local models: a proxy with the panel's far field, I(θ) = Le·A·cosθ, just under it.
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_TRUE(scene.lights[0].area_proxy);
  const auto& light = std::get<SpotLight>(scene.lights[0].source);
  EXPECT_GT(light.position.y, 1.9f);
  EXPECT_LT(light.position.y, 1.98f);
  EXPECT_EQ(light.direction, Vec3(0, -1, 0));
  EXPECT_EQ(light.cutoff, 90.0f);
  EXPECT_EQ(light.exponent, 1.0f);
  const Material* panel = nullptr;
  for (const Material& m : scene.materials)
    if (m.front.emission != Vec3(0.0f)) panel = &m;
  ASSERT_NE(panel, nullptr);
  const Vec3 intensity = light.power * light.color / (4.0f * kPi);  // I0 = Φ/4π
  EXPECT_TRUE(test::near_vec(intensity, panel->front.emission * 0.25f, 1e-4f));  // = Le·A
  EXPECT_TRUE(lights_for_global_illumination(scene.lights).empty());  // the path tracer uses the panel
}

TEST(BuiltinScenes, SpheresHaveRisingShininessInCoarseAndFineRows) {
  const Scene scene = make_builtin_scene("spheres");
  std::vector<float> coarse, fine;
  for (const Object& o : scene.objects) {
    const Mesh& mesh = scene.meshes[o.mesh];
    (mesh.vertex_count() < 200 ? coarse : fine).push_back(scene.materials[o.material].front.shininess);
  }
  ASSERT_EQ(coarse.size(), 6u);
  ASSERT_EQ(fine.size(), 6u);
  EXPECT_TRUE(std::is_sorted(coarse.begin(), coarse.end()));
  EXPECT_EQ(coarse, fine);
  EXPECT_LT(coarse.front(), coarse.back());
}

TEST(FrameCamera, ThreeQuarterViewFitsTheModel) {
  Scene scene = parse_scene_json(
      R"({"settings": {"width": 400, "height": 800}, "objects": [{"primitive": "sphere", "radius": 3,
          "transform": {"translate": [10, -2, 4]}}]})",
      "s.json");
  frame_camera(scene);
  // The target centres the projected extent, which for a tessellated sphere lies within a hair of its centre.
  EXPECT_TRUE(test::near_vec(scene.camera.target, Vec3(10, -2, 4), 0.01f));
  const Vec3 to_eye = glm::normalize(scene.camera.eye - scene.camera.target);
  EXPECT_NEAR(to_eye.y, std::sin(radians(25.0f)), 1e-5f);                 // elevation 25°
  EXPECT_NEAR(std::atan2(to_eye.x, to_eye.z), radians(35.0f), 1e-5f);     // azimuth 35° from +Z
  // Everything in view (in a portrait picture, so the width limits), and filling most of it.
  float widest = 0.0f;
  for (const Vec3& p : scene.meshes[0].positions) {
    const Vec3 w = transform_point(scene.objects[0].transform, p);
    ASSERT_TRUE(in_view(scene, w));
    widest = std::max(widest, std::abs(project(scene, w).ndc.x));
  }
  EXPECT_GT(widest, 0.8f);
}

TEST(SceneFromModel, FramedAndLitWithPowerScalingWithSize) {
  const Scene small = scene_from_model(test::data_path("models/octahedron.obj").string());
  ASSERT_EQ(small.objects.size(), 1u);
  ASSERT_EQ(small.lights.size(), 3u);
  for (const Vec3& p : small.meshes[0].positions) EXPECT_TRUE(in_view(small, p));
  EXPECT_TRUE(well_exposed(small));

  // The same model ten times larger: the same picture, so light powers 100 times larger.
  const std::string big_path = (test::output_dir() / "big.obj").string();
  std::ofstream(big_path) << "v 10 0 0\nv -10 0 0\nv 0 10 0\nv 0 -10 0\nv 0 0 10\nv 0 0 -10\n"
                             "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
  const Scene big = scene_from_model(big_path);
  ASSERT_EQ(big.lights.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(std::get<PointLight>(big.lights[i].source).power / std::get<PointLight>(small.lights[i].source).power,
                100.0f, 0.01f);
  EXPECT_NEAR(percentile(visible_radiances(big), 0.5), percentile(visible_radiances(small), 0.5), 1e-4f);
}

TEST(LoadAny, BuiltinSceneFileModelOrAClearError) {
  EXPECT_EQ(load_any("spheres").name, "spheres");
  const std::string scene_path = test::data_path("scenes/full_example.json").string();
  EXPECT_EQ(load_any(scene_path).lights.size(), 4u);
  EXPECT_EQ(load_any(test::data_path("models/octahedron.obj").string()).lights.size(), 3u);
  EXPECT_TRUE(test::throws_input_error([] { load_any("teapot"); }, "",
                                       "expected a scene file (.json), a model file (.obj, .gltf, .glb, .stl, .ply) or one of the built-in scenes: "
                                       "showcase, cornell, spheres"));
  EXPECT_TRUE(test::throws_input_error([] { load_any("model.fbx"); }, "", "expected a scene file"));
  EXPECT_TRUE(test::throws_input_error([] { load_any("model.ply"); }, "", "no such file"));
}

}  // namespace
}  // namespace shadelab
