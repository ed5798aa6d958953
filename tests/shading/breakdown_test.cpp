// The lighting sum, term by term (shading/breakdown.hpp): it is shade_side()'s own loop, so its colour
// equals shade_side()'s bit for bit on random points, lights, materials and visibilities under every
// model; its contributions add up to its sum; and on a point worked out by hand each term is the formula's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "shadelab/shading/breakdown.hpp"

namespace {

using namespace shadelab;

constexpr LightingModel kModels[] = {LightingModel::lambert, LightingModel::phong, LightingModel::blinn_phong,
                                     LightingModel::gl,      LightingModel::none,  LightingModel::toon,
                                     LightingModel::gooch,   LightingModel::baked};

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> g;
  const Vec3 v(g(rng), g(rng), g(rng));
  return glm::normalize(v);
}

std::vector<Light> random_lights(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-4.0f, 4.0f), pos(0.1f, 500.0f), unit(0.0f, 1.0f);
  std::vector<Light> lights;
  lights.push_back(Light{PointLight{Vec3(u(rng), u(rng), u(rng)), pos(rng), Vec3(unit(rng), unit(rng), unit(rng))}});
  lights.push_back(Light{DirectionalLight{random_unit(rng), Vec3(1.0f, 0.9f, 0.8f), 2.0f * unit(rng)}});
  lights.push_back(Light{SpotLight{Vec3(u(rng), u(rng), u(rng)), random_unit(rng), pos(rng), Vec3(1.0f), 60.0f * unit(rng) + 5.0f,
                                   8.0f * unit(rng)}});
  GlLight gl;
  gl.position = Vec4(u(rng), u(rng), u(rng), unit(rng) < 0.5f ? 0.0f : 1.0f);
  gl.ambient = Vec3(0.1f, 0.2f, 0.3f) * unit(rng);
  gl.diffuse = Vec3(unit(rng), unit(rng), unit(rng));
  gl.specular = Vec3(unit(rng));
  gl.attenuation = Vec3(1.0f, 0.2f * unit(rng), 0.05f * unit(rng));
  gl.spot_cutoff = unit(rng) < 0.5f ? 180.0f : 45.0f;
  gl.spot_exponent = 4.0f * unit(rng);
  lights.push_back(Light{gl});
  return lights;
}

TEST(ShadingBreakdown, EqualsShadeSideBitForBitOnRandomPointsUnderEveryModel) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f), unit(0.0f, 1.0f);
  for (int trial = 0; trial < 400; ++trial) {
    const std::vector<Light> scene_lights = random_lights(rng);
    const std::vector<ShadingLight> lights = prepare_lights(scene_lights);
    SurfaceColours m{Vec3(unit(rng), unit(rng), unit(rng)) * 0.3f, Vec3(unit(rng), unit(rng), unit(rng)),
                     Vec3(unit(rng)), Vec3(unit(rng) < 0.3f ? 0.2f : 0.0f), 1.0f + 100.0f * unit(rng)};
    std::vector<float> visibility;
    if (trial % 3 == 1)
      for (std::size_t i = 0; i < lights.size(); ++i) visibility.push_back(i % 2 == 0 ? 0.0f : unit(rng));
    for (LightingModel model : kModels) {
      ShadingContext c;
      c.model = model;
      c.lights = lights;
      c.global_ambient = Vec3(0.2f, 0.1f, 0.05f);
      c.eye = Vec3(u(rng), u(rng), 5.0f);
      c.infinite_view = random_unit(rng);
      c.local_viewer = trial % 2 == 0;
      c.orthographic = trial % 5 == 0;
      const Vec3 p(u(rng), u(rng), u(rng)), n = random_unit(rng);
      const ShadingBreakdown b = explain_shade_side(c, p, n, m, visibility);
      const Vec3 expected = shade_side(c, p, n, m, visibility);
      ASSERT_EQ(b.colour, expected) << "trial " << trial << " model " << to_string(model);
      if (model == LightingModel::none || model == LightingModel::baked) continue;
      ASSERT_EQ(b.lights.size(), lights.size());
      Vec3 sum = b.emission + b.global_ambient;
      for (const LightBreakdown& l : b.lights) sum += l.contribution;
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(sum[ch], b.sum[ch], 1e-5f * (1.0f + std::abs(b.sum[ch])));
      if (model != LightingModel::gl) {
        EXPECT_EQ(b.sum, b.colour);  // only gl (and none) clamp
      }
    }
  }
}

TEST(ShadingBreakdown, APointLightStraightAboveShowsEachTermOfTheFormula) {
  // Φ = 100 W, d = 2 straight above a surface facing up, the eye straight above too (V = N = L):
  //   d_l = s_l = Φ/(4π²), att = 1/d², N·L = 1, N·H = 1, S = 1^n = 1.
  const std::vector<Light> scene_lights{Light{PointLight{Vec3(0, 2, 0), 100.0f, Vec3(1.0f)}}};
  const std::vector<ShadingLight> lights = prepare_lights(scene_lights);
  ShadingContext c;
  c.model = LightingModel::blinn_phong;
  c.lights = lights;
  c.global_ambient = Vec3(0.5f);
  c.eye = Vec3(0, 10, 0);
  const SurfaceColours m{Vec3(0.2f), Vec3(0.8f, 0.5f, 0.25f), Vec3(0.5f), Vec3(0.1f, 0.0f, 0.0f), 16.0f};
  const ShadingBreakdown b = explain_shade_side(c, Vec3(0.0f), Vec3(0, 1, 0), m);
  const float pi = 3.14159265f, light = 100.0f / (4.0f * pi * pi);
  ASSERT_EQ(b.lights.size(), 1u);
  const LightBreakdown& l = b.lights[0];
  EXPECT_FLOAT_EQ(l.incidence.distance, 2.0f);
  EXPECT_FLOAT_EQ(l.attenuation, 0.25f);
  EXPECT_FLOAT_EQ(l.spot, 1.0f);
  EXPECT_FLOAT_EQ(l.terms.n_dot_l, 1.0f);
  EXPECT_FLOAT_EQ(l.terms.specular_cosine, 1.0f);
  EXPECT_FLOAT_EQ(l.terms.specular_factor, 1.0f);
  EXPECT_EQ(b.emission, m.emission);
  EXPECT_EQ(b.global_ambient, Vec3(0.1f));
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_FLOAT_EQ(l.terms.diffuse[ch], m.diffuse[ch] * light);
    EXPECT_FLOAT_EQ(l.terms.specular[ch], 0.5f * light);
    EXPECT_FLOAT_EQ(l.contribution[ch], 0.25f * (m.diffuse[ch] + 0.5f) * light);
  }
  // Behind the surface the light gives no diffuse and no specular (f = 0), and the breakdown says so.
  const ShadingBreakdown under = explain_shade_side(c, Vec3(0.0f), Vec3(0, -1, 0), m);
  EXPECT_FLOAT_EQ(under.lights[0].terms.n_dot_l, -1.0f);
  EXPECT_EQ(under.lights[0].terms.diffuse, Vec3(0.0f));
  EXPECT_EQ(under.lights[0].terms.specular_factor, 0.0f);
}

TEST(ShadingBreakdown, ALightOutsideItsConeIsShownAsSkipped) {
  const std::vector<Light> scene_lights{Light{SpotLight{Vec3(0, 2, 0), Vec3(1, 0, 0), 100.0f, Vec3(1.0f), 20.0f, 0.0f}}};
  const std::vector<ShadingLight> lights = prepare_lights(scene_lights);
  ShadingContext c;
  c.lights = lights;
  const ShadingBreakdown b = explain_shade_side(c, Vec3(0.0f), Vec3(0, 1, 0), SurfaceColours{});
  ASSERT_EQ(b.lights.size(), 1u);
  EXPECT_TRUE(b.lights[0].skipped);
  EXPECT_EQ(b.lights[0].spot, 0.0f);
  EXPECT_EQ(b.lights[0].contribution, Vec3(0.0f));
}

}  // namespace
