// The shadowed Phong shader's batched fragment stage (per-pixel visibilities, then shade_batch in SIMD)
// against its per-pixel fragment(): the same colours within 1e-5 relative on a floor half in a box's
// shadow, two lights (one shadowed, one not), both sides; and some of the points really are in shadow.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shadelab/core/transform.hpp"
#include "shadelab/raster/shadowed_shaders.hpp"
#include "shadelab/scene/primitives.hpp"

namespace {

using namespace shadelab;

TEST(ShadowedPhongFragmentBatch, EqualsFragmentInAndOutOfShadow) {
  Material material;
  material.front.ambient = Vec3(0.2f);
  material.front.diffuse = Vec3(0.7f);
  material.front.specular = Vec3(0.3f);
  material.front.shininess = 20.0f;
  material.back = material.front;
  material.back.diffuse = Vec3(0.1f, 0.9f, 0.2f);
  Scene scene;
  scene.camera.eye = Vec3(2.0f, 4.5f, 4.5f);
  scene.materials = {material};
  scene.meshes = {make_plane(Vec2(8.0f), 1, 1), make_cube(1.0f)};
  scene.objects = {Object{0, 0, Mat4(1.0f)}, Object{1, 0, translate(Vec3(0.0f, 1.0f, 0.0f))}};
  scene.lights = {Light{PointLight{Vec3(0.0f, 4.0f, 0.0f), 800.0f, Vec3(1.0f)}},
                  Light{DirectionalLight{glm::normalize(Vec3(-1.0f, -1.0f, 0.0f)), Vec3(0.5f), 1.0f}}};
  for (const bool two_sided : {false, true}) {
    RenderSettings settings;
    settings.lighting = LightingModel::phong;
    settings.shading = ShadingModel::phong;
    settings.shadows = true;
    settings.two_sided = two_sided;
    const std::vector<ShadingLight> lights = prepare_lights(scene.lights);
    const ShadingContext context = make_shading_context(scene, settings, lights);
    const ShadowMaps maps = build_shadow_maps(scene, lights, 1, ShadowMapOptions{512, 512});
    const ShadowedPhongShader shader{PhongShader{make_object_uniforms(Mat4(1.0f), Mat4(1.0f), context, material)}, &maps};

    // one floor triangle (y = 0, normal +Y), points on a line through the box's shadow
    PrimitiveInput<6> tri;
    const Vec3 corner[3] = {Vec3(-4.0f, 0.0f, 4.0f), Vec3(4.0f, 0.0f, 4.0f), Vec3(-4.0f, 0.0f, -4.0f)};
    for (std::size_t k = 0; k < 3; ++k) tri.vertices[k].set(0, corner[k]), tri.vertices[k].set(3, Vec3(0.0f, 1.0f, 0.0f));
    const ShadowedPhongShader::Face face = shader.primitive(tri);
    for (const bool front : {true, false}) {
      constexpr std::size_t n = 37;  // a tail on every vector width
      FragmentBatch<6> batch;
      batch.reserve(n);
      batch.count = n;
      std::vector<Varyings<6>> each(n);
      for (std::size_t k = 0; k < n; ++k) {
        const float t = static_cast<float>(k) / static_cast<float>(n - 1);
        each[k].set(0, Vec3(-3.0f + 6.0f * t, 0.0f, 0.3f - 0.6f * t));
        each[k].set(3, Vec3(0.0f, 1.3f, 0.0f));  // interpolated normals are not unit
        for (int i = 0; i < 6; ++i) batch.varying[static_cast<std::size_t>(i)][k] = each[k][i];
      }
      shader.fragment_batch(batch, front, face);
      int shadowed = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3 expected = shader.fragment(each[k], FragmentContext{front, 0, 0, 0}, face);
        const Vec3 unshadowed = shader.phong.fragment(each[k], FragmentContext{front, 0, 0, 0});
        if (expected != unshadowed) ++shadowed;
        const Vec3 actual(batch.r[k], batch.g[k], batch.b[k]);
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(actual[c], expected[c], 1e-5f * std::abs(expected[c]) + 1e-9f)
              << "two-sided " << two_sided << " front " << front << " fragment " << k;
      }
      if (front) {
        EXPECT_GT(shadowed, 3) << "two-sided " << two_sided;  // the test sees the shadow
      }
    }
  }
}

}  // namespace
