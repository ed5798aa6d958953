// The non-photorealistic models (toon, gooch) against their defining formulas on analytic cases, and the
// batched shader against the scalar one for them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shadelab/shading/lighting.hpp"
#include "shadelab/shading/shade_batch.hpp"
#include "shadelab/shading/surface.hpp"

namespace {

using namespace shadelab;

constexpr float kPiF = 3.14159265358979f;

// An OpenGL directional light toward `to_light`, diffuse and specular white: a surface facing it reflects
// exactly ρd (and ρs), so each term reads off the colour.
Light white_gl_light(Vec3 to_light) {
  GlLight g;
  g.position = Vec4(to_light, 0.0f);
  g.diffuse = g.specular = Vec3(1.0f);
  return Light{g};
}

struct Fixture {
  std::vector<ShadingLight> lights;
  ShadingContext context;
  SurfaceColours colours;

  Fixture(LightingModel model, std::vector<Light> scene_lights) {
    lights = prepare_lights(scene_lights);
    context.model = model;
    context.lights = lights;
    context.global_ambient = Vec3(0.0f);
    context.eye = Vec3(0, 10, 0);
    colours.ambient = Vec3(0.0f);
    colours.diffuse = Vec3(0.8f, 0.5f, 0.25f);
    colours.specular = Vec3(0.0f);
    colours.shininess = 20.0f;
  }
  Vec3 at(Vec3 n, std::span<const float> visibility = {}) const {
    return shade_side(context, Vec3(0.0f), n, colours, visibility);
  }
};

void expect_near(Vec3 actual, Vec3 expected, float tolerance = 1e-6f) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << "channel " << c;
}

// The unit vector at `degrees` from +Y toward +X.
Vec3 tilted(float degrees) { return Vec3(std::sin(degrees * kPiF / 180.0f), std::cos(degrees * kPiF / 180.0f), 0.0f); }

TEST(ToonBand, TheCosineInLitSteps) {
  // B = ⌈bands·cosθ⌉/bands, 0 where cosθ ≤ 0.
  EXPECT_FLOAT_EQ(toon_band(0.6f, 4), 0.75f);   // 2.4 → 3
  EXPECT_FLOAT_EQ(toon_band(0.26f, 4), 0.5f);   // 1.04 → 2
  EXPECT_FLOAT_EQ(toon_band(0.2f, 4), 0.25f);   // 0.8 → 1
  EXPECT_FLOAT_EQ(toon_band(0.99f, 4), 1.0f);
  EXPECT_FLOAT_EQ(toon_band(1.0f, 4), 1.0f);
  EXPECT_FLOAT_EQ(toon_band(0.0f, 4), 0.0f);    // the terminator stays Lambert's
  EXPECT_FLOAT_EQ(toon_band(-0.5f, 4), 0.0f);
  EXPECT_FLOAT_EQ(toon_band(0.01f, 1), 1.0f);   // one band: a hard terminator
  EXPECT_FLOAT_EQ(toon_band(0.4f, 3), 2.0f / 3.0f);
}

TEST(Toon, ALightAtAKnownAngleLandsInItsBand) {
  // cosθ = 0.6 (θ = 53.13°): with 4 bands B = 0.75, so L = 0.75·ρd; with 2 bands B = 1.
  Fixture f(LightingModel::toon, {white_gl_light(tilted(std::acos(0.6f) * 180.0f / kPiF))});
  expect_near(f.at(Vec3(0, 1, 0)), 0.75f * f.colours.diffuse);
  f.context.toon_bands = 2;
  expect_near(f.at(Vec3(0, 1, 0)), f.colours.diffuse);
  // A light 80° from the normal (cosθ = 0.174) with 4 bands: the first step, a quarter.
  Fixture low(LightingModel::toon, {white_gl_light(tilted(80.0f))});
  expect_near(low.at(Vec3(0, 1, 0)), 0.25f * low.colours.diffuse);
  // 100°: behind the terminator, nothing.
  Fixture behind(LightingModel::toon, {white_gl_light(tilted(100.0f))});
  expect_near(behind.at(Vec3(0, 1, 0)), Vec3(0.0f));
}

TEST(Toon, EachBandHasOneColour) {
  // Sweep the normal through the lit half: the colour takes only the values k/bands·ρd, k = 0..bands.
  Fixture f(LightingModel::toon, {white_gl_light(Vec3(0, 1, 0))});
  f.context.toon_bands = 3;
  for (float degrees = -179.0f; degrees < 180.0f; degrees += 0.5f) {
    const Vec3 c = f.at(tilted(degrees));
    const float k = c.r / f.colours.diffuse.r * 3.0f;
    EXPECT_NEAR(k, std::round(k), 1e-5f) << degrees << "°";
    const float cosine = std::cos(degrees * kPiF / 180.0f);
    EXPECT_NEAR(c.r, toon_band(cosine, 3) * f.colours.diffuse.r, 1e-6f) << degrees << "°";
  }
}

TEST(Toon, HardHighlightIsBlinnPhongThresholdedAtAHalf) {
  // Light straight above, eye straight above: N·H = 1, so T = 1 and the highlight adds ρs in full.
  Fixture f(LightingModel::toon, {white_gl_light(Vec3(0, 1, 0))});
  f.colours.specular = Vec3(0.1f);
  expect_near(f.at(Vec3(0, 1, 0)), f.colours.diffuse + Vec3(0.1f));
  // Tilt the normal until (N·H)^n falls below ½: the highlight vanishes at once, no falloff.
  // N·H = cos φ with H = +Y; cos(φ)^20 = ½ at φ = acos(0.5^(1/20)) = 15.0°.
  const float edge = std::acos(std::pow(0.5f, 1.0f / 20.0f)) * 180.0f / kPiF;
  const Vec3 inside = f.at(tilted(edge - 0.5f)), outside = f.at(tilted(edge + 0.5f));
  const float band_inside = toon_band(std::cos((edge - 0.5f) * kPiF / 180.0f), 4);
  const float band_outside = toon_band(std::cos((edge + 0.5f) * kPiF / 180.0f), 4);
  expect_near(inside, band_inside * f.colours.diffuse + Vec3(0.1f));
  expect_near(outside, band_outside * f.colours.diffuse);
}

TEST(Toon, RimOnTheLitSideOfTheSilhouette) {
  // Eye along +Y (infinitely far: orthographic), light along +X. A normal 80° from the eye toward the
  // light has N·V = cos 80° = 0.17 ≤ 0.3 and N·L = 0.98 > 0: the rim adds ρs·s_l; 60° (N·V = 0.5) does not.
  Fixture f(LightingModel::toon, {white_gl_light(Vec3(1, 0, 0))});
  f.context.orthographic = true;
  f.context.infinite_view = Vec3(0, 1, 0);
  f.colours.specular = Vec3(0.1f);
  f.colours.shininess = 1000.0f;  // no highlight at these angles
  const Vec3 rim_normal = tilted(80.0f), plain_normal = tilted(60.0f);
  const Vec3 without = f.at(rim_normal);
  f.context.toon_rim = true;
  expect_near(f.at(rim_normal), without + Vec3(0.1f));
  expect_near(f.at(plain_normal), toon_band(std::sin(60.0f * kPiF / 180.0f), 4) * f.colours.diffuse);
  // On the unlit side (N·L < 0) there is no rim.
  expect_near(f.at(tilted(-80.0f)), Vec3(0.0f));
}

TEST(GoochTone, TheCoolAndWarmEndsAndTheMiddle) {
  const Vec3 kd(0.8f, 0.5f, 0.25f);
  const Vec3 cool = Vec3(0, 0, 0.4f) + 0.2f * kd, warm = Vec3(0.4f, 0.4f, 0) + 0.6f * kd;
  expect_near(gooch_cool(kd), cool);
  expect_near(gooch_warm(kd), warm);
  expect_near(gooch_tone(kd, -1.0f), cool);
  expect_near(gooch_tone(kd, 0.0f), 0.5f * (cool + warm));
  expect_near(gooch_tone(kd, 1.0f), warm);
  EXPECT_FLOAT_EQ(gooch_weight(0.5f), 0.75f);
}

TEST(Gooch, ShadeAtNDotLMinusOneZeroAndOne) {
  // Light along +Y; normals −Y, +X and +Y give N·L = −1, 0, 1: k_cool, the mean of the two, k_warm.
  Fixture f(LightingModel::gooch, {white_gl_light(Vec3(0, 1, 0))});
  const Vec3 kd = f.colours.diffuse;
  expect_near(f.at(Vec3(0, -1, 0)), gooch_cool(kd));
  expect_near(f.at(Vec3(1, 0, 0)), 0.5f * (gooch_cool(kd) + gooch_warm(kd)));
  expect_near(f.at(Vec3(0, 1, 0)), gooch_warm(kd));
  // The highlight: eye and light straight above, N·H = 1, adds ρs in full (white, as the paper's).
  f.colours.specular = Vec3(0.3f);
  expect_near(f.at(Vec3(0, 1, 0)), gooch_warm(kd) + Vec3(0.3f));
  // Emission adds; ambient does not (the cool tone stands in for it).
  f.colours.emission = Vec3(0.05f);
  f.colours.ambient = Vec3(1.0f);
  f.context.global_ambient = Vec3(1.0f);
  expect_near(f.at(Vec3(0, -1, 0)), gooch_cool(kd) + Vec3(0.05f));
}

TEST(Gooch, TheFirstLightAloneDrivesIt) {
  // A second light (and a dimmer, coloured first one) changes nothing: the tones are display colours
  // from the first enabled light's direction.
  Fixture one(LightingModel::gooch, {white_gl_light(Vec3(0, 1, 0))});
  Light dim = white_gl_light(Vec3(0, 1, 0));
  std::get<GlLight>(dim.source).diffuse = Vec3(0.1f, 0.0f, 0.0f);
  Fixture two(LightingModel::gooch, {dim, white_gl_light(Vec3(0, -1, 0))});
  for (float degrees : {-150.0f, -60.0f, 0.0f, 45.0f, 120.0f}) expect_near(two.at(tilted(degrees)), one.at(tilted(degrees)));
  // No light: emission only.
  Fixture none(LightingModel::gooch, {});
  expect_near(none.at(Vec3(0, 1, 0)), Vec3(0.0f));
}

TEST(Gooch, AShadowedKeyLightTakesTheCoolTone) {
  Fixture f(LightingModel::gooch, {white_gl_light(Vec3(0, 1, 0))});
  const float hidden = 0.0f, half = 0.5f;
  expect_near(f.at(Vec3(0, 1, 0), std::span<const float>(&hidden, 1)), gooch_cool(f.colours.diffuse));
  // Half visible: t = ½·(1 + 1)/2 = ½, the middle tone.
  expect_near(f.at(Vec3(0, 1, 0), std::span<const float>(&half, 1)),
              0.5f * (gooch_cool(f.colours.diffuse) + gooch_warm(f.colours.diffuse)));
}

TEST(GoochSplit, TheTexelMultipliesOnlyTheDiffusePartOfTheTones) {
  // Textured Gouraud and flat pixels are M·T + A (surface.hpp). Gooch's tones are affine in ρd, so the
  // split must put the constant blue and yellow in A: with a white texel the sum is shade_side() itself,
  // and with a texel T the tone is that of ρd·T.
  Fixture f(LightingModel::gooch, {white_gl_light(Vec3(0, 1, 0))});
  f.colours.specular = Vec3(0.2f);
  for (float degrees : {-120.0f, 0.0f, 70.0f}) {
    const Vec3 n = tilted(degrees);
    const SplitColour split = shade_split(f.context, Vec3(0.0f), n, f.colours);
    expect_near(modulate(f.context, split, Vec3(1.0f)), f.at(n), 1e-6f);
    const Vec3 texel(0.5f, 1.0f, 0.25f);
    SurfaceColours textured = f.colours;
    textured.diffuse *= texel;
    expect_near(modulate(f.context, split, texel), shade_side(f.context, Vec3(0.0f), n, textured), 1e-6f);
  }
}

TEST(ShadeBatchNpr, EqualsTheScalarShaderBitForBit) {
  // The batch routes toon and gooch through shade_side(): the same floats, lane for lane, with two-sided
  // back faces and shadow visibilities.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Light> scene_lights{Light{PointLight{Vec3(2, 3, 1), 80.0f, Vec3(1.0f)}}, white_gl_light(Vec3(-1, 1, 0.5f))};
  const std::vector<ShadingLight> lights = prepare_lights(scene_lights);
  for (LightingModel model : {LightingModel::toon, LightingModel::gooch}) {
    ShadingContext context;
    context.model = model;
    context.lights = lights;
    context.eye = Vec3(0, 1, 5);
    context.two_sided = true;
    context.toon_rim = true;
    context.toon_bands = 3;
    SurfaceColours colours;
    colours.specular = Vec3(0.4f);
    colours.shininess = 30.0f;
    constexpr std::size_t n = 37;
    std::vector<float> px(n), py(n), pz(n), nx(n), ny(n), nz(n), r(n), g(n), b(n), vis(2 * n);
    std::vector<std::uint8_t> front(n);
    for (std::size_t k = 0; k < n; ++k) {
      px[k] = u(rng), py[k] = u(rng), pz[k] = u(rng);
      const Vec3 normal = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
      nx[k] = normal.x, ny[k] = normal.y, nz[k] = normal.z;
      front[k] = k % 3 != 0;
      vis[k] = k % 4 == 0 ? 0.0f : 1.0f;
      vis[n + k] = k % 5 == 0 ? 0.5f : 1.0f;
    }
    shade_batch(context, PointBatch{px, py, pz, nx, ny, nz, front}, colours, ColourBatch{r, g, b}, vis);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3 normal(nx[k], ny[k], nz[k]);
      const float seen[2] = {vis[k], vis[n + k]};
      const Vec3 expected = shade_side(context, Vec3(px[k], py[k], pz[k]), front[k] ? normal : -normal, colours, seen);
      EXPECT_EQ(r[k], expected.r) << to_string(model) << " point " << k;
      EXPECT_EQ(g[k], expected.g) << to_string(model) << " point " << k;
      EXPECT_EQ(b[k], expected.b) << to_string(model) << " point " << k;
    }
  }
}

}  // namespace
