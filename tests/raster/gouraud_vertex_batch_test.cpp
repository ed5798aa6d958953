// Gouraud's batched vertex stage (shade_batch, SIMD) against its per-vertex vertex(): the same clip
// positions and both colours within 1e-5 relative, with and without two-sided lighting, for a mirroring
// model matrix and a zero normal; and GlFlatShader, which takes Gouraud's vertex colours, the same.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "shadelab/core/transform.hpp"
#include "batch_fixture.hpp"
#include "shadelab/raster/shaders.hpp"

namespace {

using namespace shadelab;

template <class S>
void expect_batch_equals_vertex(const S& shader, const std::vector<VertexInput>& in, const char* what) {
  const std::size_t n = in.size();
  std::vector<Varyings<6>> batch(n);
  std::vector<Vec4> clip(n);
  shader.vertex_batch(in, batch, clip);
  for (std::size_t k = 0; k < n; ++k) {
    Varyings<6> each;
    const Vec4 expected_clip = shader.vertex(in[k], each);
    for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(clip[k][c], expected_clip[c]) << what << " vertex " << k;
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(batch[k][i], each[i], 1e-5f * std::abs(each[i]) + 1e-9f) << what << " vertex " << k << " varying " << i;
  }
}

TEST(GouraudVertexBatch, EqualsVertexOnBothSides) {
  const std::vector<ShadingLight> lights = test::batch_test_lights();
  const Material material = test::batch_test_material();

  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  constexpr std::size_t n = 37;  // a tail on every vector width
  std::vector<VertexInput> in(n);
  for (std::size_t k = 0; k < n; ++k) {
    in[k].position = Vec3(u(rng), u(rng), u(rng));
    in[k].normal = k + 1 == n ? Vec3(0.0f) : Vec3(u(rng), u(rng), u(rng) + 1.5f);  // the last: shades as unlit
    in[k].index = static_cast<std::uint32_t>(k);
  }
  // a rotation, a translation and a mirror (x scaled by −1.5): the normal matrix is not the model's 3×3
  const Mat4 model = glm::scale(glm::translate(glm::rotate(Mat4(1.0f), 0.4f, Vec3(0.0f, 1.0f, 0.0f)), Vec3(0.2f, 0.0f, -0.3f)),
                                Vec3(-1.5f, 1.0f, 0.8f));
  const Mat4 view_projection = glm::perspective(0.8f, 1.5f, 0.1f, 100.0f) *
                               glm::lookAt(Vec3(0.0f, 1.0f, 4.0f), Vec3(0.0f), Vec3(0.0f, 1.0f, 0.0f));
  for (const LightingModel model_kind : {LightingModel::lambert, LightingModel::phong, LightingModel::blinn_phong,
                                         LightingModel::gl})
    for (const bool two_sided : {false, true}) {
      ShadingContext context;
      context.model = model_kind;
      context.lights = lights;
      context.eye = Vec3(0.0f, 1.0f, 4.0f);
      context.infinite_view = glm::normalize(context.eye);
      context.two_sided = two_sided;
      const GouraudShader gouraud{make_object_uniforms(view_projection, model, context, material)};
      SCOPED_TRACE(testing::Message() << "model " << int(model_kind) << " two-sided " << two_sided);
      expect_batch_equals_vertex(gouraud, in, "gouraud");
      expect_batch_equals_vertex(GlFlatShader{gouraud}, in, "gl-flat");
      if (two_sided) {  // the back colour is the back side's, not the front's
        std::vector<Varyings<6>> out(n);
        std::vector<Vec4> clip(n);
        gouraud.vertex_batch(in, out, clip);
        EXPECT_NE(out[0].vec3(0), out[0].vec3(3));
      }
    }
}

}  // namespace
