// shade_batch() against the scalar shade_side(), point by point, on random points, normals and lights of
// every kind, under every lighting model and viewer convention, on every instruction set Highway compiled
// (each forced in turn with hwy::SetSupportedTargetsForTest).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include "hwy/targets.h"
#include "shadelab/shading/lighting.hpp"
#include "shadelab/shading/shade_batch.hpp"

namespace {

using namespace shadelab;

struct Points {
  std::vector<float> px, py, pz, nx, ny, nz;
  std::vector<std::uint8_t> front;
  PointBatch batch() const { return PointBatch{px, py, pz, nx, ny, nz, front}; }
};

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (;;) {
    const Vec3 v(g(rng), g(rng), g(rng));
    if (glm::length(v) > 1e-3f) return glm::normalize(v);
  }
}

Points random_points(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  Points p;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 normal = random_unit(rng);
    p.px.push_back(u(rng)), p.py.push_back(u(rng)), p.pz.push_back(u(rng));
    p.nx.push_back(normal.x), p.ny.push_back(normal.y), p.nz.push_back(normal.z);
    p.front.push_back(rng() % 3 == 0 ? 0 : 1);
  }
  return p;
}

// Lights of every form: directional, point, spot (cone and exponent), with random attenuation.
std::vector<ShadingLight> random_lights(std::mt19937& rng, int count) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<ShadingLight> lights;
  for (int i = 0; i < count; ++i) {
    ShadingLight l;
    const int kind = i % 4;
    if (kind == 0) {
      l.position = Vec4(random_unit(rng), 0.0f);
    } else {
      l.position = Vec4(random_unit(rng) * (1.0f + 4.0f * u(rng)), 1.0f);
      l.attenuation = Vec3(u(rng), 0.5f * u(rng), 0.3f * u(rng));
      if (i % 5 == 1) l.attenuation = Vec3(0.0f, 0.0f, 1.0f);  // the inverse-square law
    }
    if (kind >= 2) {  // a spot: cone of 10°–80°, exponent 0–100 (0 sometimes exactly)
      l.spot_direction = glm::normalize(-Vec3(l.position) + 0.5f * random_unit(rng));
      l.spot_cos_cutoff = std::cos((10.0f + 70.0f * u(rng)) * 3.14159265f / 180.0f);
      l.spot_exponent = kind == 2 ? 0.0f : 100.0f * u(rng);
    }
    l.ambient = Vec3(0.1f * u(rng), 0.1f * u(rng), 0.1f * u(rng));
    l.diffuse = Vec3(u(rng), u(rng), u(rng));
    l.specular = Vec3(u(rng), u(rng), u(rng));
    lights.push_back(l);
  }
  return lights;
}

// |batch − scalar| / max(|scalar|, 1e-6) over every channel of every point, for one configuration.
float max_relative_error(const ShadingContext& context, const Points& points, const SurfaceColours& colours,
                         std::span<const float> visibility) {
  const std::size_t n = points.px.size();
  std::vector<float> r(n, -1.0f), g(n, -1.0f), b(n, -1.0f);
  shade_batch(context, points.batch(), colours, ColourBatch{r, g, b}, visibility);
  float worst = 0.0f;
  std::vector<float> vis(context.lights.size());
  for (std::size_t k = 0; k < n; ++k) {
    Vec3 normal(points.nx[k], points.ny[k], points.nz[k]);
    if (context.two_sided && !points.front[k]) normal = -normal;
    for (std::size_t i = 0; i < vis.size() && !visibility.empty(); ++i) vis[i] = visibility[i * n + k];
    const Vec3 expected = shade_side(context, Vec3(points.px[k], points.py[k], points.pz[k]), normal, colours,
                                     visibility.empty() ? std::span<const float>{} : std::span<const float>(vis));
    const Vec3 actual(r[k], g[k], b[k]);
    for (int c = 0; c < 3; ++c) {
      const float err = std::abs(actual[c] - expected[c]) / std::max(std::abs(expected[c]), 1e-6f);
      if (!(err <= 1e-5f))
        ADD_FAILURE() << "point " << k << " channel " << c << ": " << actual[c] << " vs shade_side " << expected[c];
      worst = std::max(worst, err);
    }
  }
  return worst;
}

// Every model × viewer convention × one/two-sided × with and without visibility, N with tails.
float max_error_over_everything(std::mt19937& rng) {
  float worst = 0.0f;
  const LightingModel models[] = {LightingModel::lambert, LightingModel::phong, LightingModel::blinn_phong,
                                  LightingModel::gl, LightingModel::none};
  for (const std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{17}, std::size_t{33}, std::size_t{515}}) {
    const Points points = random_points(rng, n);
    const std::vector<ShadingLight> lights = random_lights(rng, 9);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    SurfaceColours colours{Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)),
                           Vec3(0.1f * u(rng)), n == 7 ? 0.0f : 1.0f + 127.0f * u(rng)};
    std::vector<float> visibility(lights.size() * n);
    for (float& v : visibility) v = rng() % 3 == 0 ? 0.0f : (rng() % 2 ? 1.0f : u(rng));
    for (const LightingModel model : models)
      for (int variant = 0; variant < 8; ++variant) {
        ShadingContext context;
        context.model = model;
        context.lights = lights;
        context.global_ambient = Vec3(0.2f, 0.15f, 0.1f);
        context.eye = Vec3(0.5f, 3.0f, 4.0f);
        context.infinite_view = glm::normalize(context.eye);
        context.local_viewer = variant & 1;
        context.orthographic = variant & 2;
        context.two_sided = variant & 4;
        SCOPED_TRACE(testing::Message() << "N " << n << " model " << int(model) << " variant " << variant);
        worst = std::max(worst, max_relative_error(context, points, colours, {}));
        worst = std::max(worst, max_relative_error(context, points, colours, visibility));
      }
  }
  return worst;
}

TEST(ShadeBatch, EqualsShadeSideOnEveryCompiledTarget) {
  const auto targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (const auto target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_STREQ(shade_batch_target(), hwy::TargetName(target));
    std::mt19937 rng(8);
    const float worst = max_error_over_everything(rng);
    std::printf("shade_batch on %s: max relative error %.3g against shade_side\n", hwy::TargetName(target), worst);
    RecordProperty(std::string("max_rel_error_") + hwy::TargetName(target), std::to_string(worst));
  }
  hwy::SetSupportedTargetsForTest(0);  // back to the CPU's own best
}

TEST(ShadeBatch, NoPointsWritesNothing) {
  ShadingContext context;
  std::vector<float> r, g, b;
  shade_batch(context, PointBatch{}, SurfaceColours{}, ColourBatch{r, g, b});
  SUCCEED();
}

TEST(ShadeBatch, WritesOnlyTheFirstNColours) {
  std::mt19937 rng(3);
  const Points points = random_points(rng, 5);
  const std::vector<ShadingLight> lights = random_lights(rng, 3);
  ShadingContext context;
  context.lights = lights;
  std::vector<float> r(9, -7.0f), g(9, -7.0f), b(9, -7.0f);
  shade_batch(context, points.batch(), SurfaceColours{}, ColourBatch{r, g, b});
  for (std::size_t k = 5; k < 9; ++k) {
    EXPECT_EQ(r[k], -7.0f);
    EXPECT_EQ(g[k], -7.0f);
    EXPECT_EQ(b[k], -7.0f);
  }
  EXPECT_NE(r[0], -7.0f);
}

TEST(ShadeBatch, RefusesArraysOfDifferentLengths) {
  std::mt19937 rng(4);
  Points points = random_points(rng, 4);
  points.nz.pop_back();
  ShadingContext context;
  std::vector<float> r(4), g(4), b(4);
  EXPECT_THROW(shade_batch(context, points.batch(), SurfaceColours{}, ColourBatch{r, g, b}), std::invalid_argument);
}

// x^0 = 1 even at x = 0 (std::pow's rule): a shininess of 0 gives the full specular colour wherever N·L > 0.
TEST(ShadeBatch, ZeroShininessIsOneEvenWhereTheHighlightIsZero) {
  ShadingLight light;
  light.position = Vec4(0, 0, 1, 0);
  light.diffuse = Vec3(0.0f);
  light.specular = Vec3(1.0f);
  const std::vector<ShadingLight> lights{light};
  ShadingContext context;
  context.model = LightingModel::phong;
  context.lights = lights;
  context.global_ambient = Vec3(0.0f);
  context.orthographic = true;
  context.infinite_view = glm::normalize(Vec3(0, 1, -1));  // R = +Z, so R·V < 0: max(R·V, 0) = 0
  SurfaceColours m{Vec3(0.0f), Vec3(0.0f), Vec3(0.5f), Vec3(0.0f), 0.0f};
  const std::vector<float> zero{0.0f}, up{1.0f};
  std::vector<float> r(1), g(1), b(1);
  shade_batch(context, PointBatch{zero, zero, zero, zero, zero, up, {}}, m, ColourBatch{r, g, b});
  EXPECT_EQ(r[0], 0.5f);
  m.shininess = 10.0f;
  shade_batch(context, PointBatch{zero, zero, zero, zero, zero, up, {}}, m, ColourBatch{r, g, b});
  EXPECT_EQ(r[0], 0.0f);
}

}  // namespace
