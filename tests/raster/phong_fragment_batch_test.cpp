// Phong shading's batched fragment stage (shade_batch, SIMD) against its per-pixel fragment(): the same
// colours within 1e-5 relative, on both sides, with and without two-sided lighting, and for a zero normal.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "batch_fixture.hpp"
#include "shadelab/raster/shaders.hpp"

namespace {

using namespace shadelab;

TEST(PhongFragmentBatch, EqualsFragmentOnBothSides) {
  const std::vector<ShadingLight> lights = test::batch_test_lights();
  const Material material = test::batch_test_material();

  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (const LightingModel model : {LightingModel::phong, LightingModel::blinn_phong, LightingModel::gl})
    for (const bool two_sided : {false, true})
      for (const bool front : {true, false}) {
        ShadingContext context;
        context.model = model;
        context.lights = lights;
        context.eye = Vec3(0.0f, 1.0f, 4.0f);
        context.infinite_view = glm::normalize(context.eye);
        context.two_sided = two_sided;
        PhongShader shader;
        shader.u.context = &context;
        shader.u.material = &material;

        constexpr std::size_t n = 37;  // a tail on every vector width
        FragmentBatch<6> batch;
        batch.reserve(n);
        batch.count = n;
        std::vector<Varyings<6>> each(n);
        for (std::size_t k = 0; k < n; ++k) {
          // interpolated normals are not unit; the last one is zero (shades as unlit, not NaN)
          const Vec3 p(u(rng), u(rng), u(rng)), normal = k + 1 == n ? Vec3(0.0f) : Vec3(u(rng), u(rng), u(rng) + 1.5f);
          each[k].set(0, p);
          each[k].set(3, normal);
          for (int i = 0; i < 6; ++i) batch.varying[static_cast<std::size_t>(i)][k] = each[k][i];
        }
        shader.fragment_batch(batch, front);
        for (std::size_t k = 0; k < n; ++k) {
          const Vec3 expected = shader.fragment(each[k], FragmentContext{front, 0, 0, 0});
          const Vec3 actual(batch.r[k], batch.g[k], batch.b[k]);
          for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(actual[c], expected[c], 1e-5f * std::abs(expected[c]) + 1e-9f)
                << "model " << int(model) << " two-sided " << two_sided << " front " << front << " fragment " << k;
        }
      }
}

}  // namespace
