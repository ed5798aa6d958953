// The lighting models against values worked out by hand from their formulas
// (the lecture's radiometric models, and the OpenGL 2.1 §2.14.1 equation for `gl`).
#include <gtest/gtest.h>

#include <cmath>

#include "shadelab/shading/lighting.hpp"

namespace {

using namespace shadelab;

constexpr float kPiF = 3.14159265358979f;

struct Fixture {
  std::vector<ShadingLight> lights;
  ShadingContext context;
  Material material;

  explicit Fixture(LightingModel model, std::vector<Light> scene_lights) {
    lights = prepare_lights(scene_lights);
    context.model = model;
    context.lights = lights;
    context.global_ambient = Vec3(0.0f);
    context.eye = Vec3(0, 10, 0);
    context.infinite_view = Vec3(0, 0, 1);
    material.front.ambient = Vec3(0.0f);
    material.front.diffuse = Vec3(0.8f, 0.5f, 0.25f);
    material.front.specular = Vec3(0.0f);
    material.back = material.front;
  }
  Vec3 at(Vec3 p, Vec3 n, bool front = true) const { return shade(context, SurfacePoint{p, n, front}, material); }
};

void expect_rel(Vec3 actual, Vec3 expected, float rel = 1e-5f) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], rel * std::abs(expected[c]) + 1e-9f) << "channel " << c;
}

Light point(Vec3 p, float power) { return Light{PointLight{p, power, Vec3(1.0f)}}; }

TEST(Lambert, PointLightAtTheFootPoint) {
  // L = (ρd/π) cosθ Φ/(4πd²) with Φ = 100 W at d = 2 straight above: cosθ = 1.
  Fixture f(LightingModel::lambert, {point(Vec3(0, 2, 0), 100.0f)});
  const float e = 100.0f / (4 * kPiF * 4);
  expect_rel(f.at(Vec3(0), Vec3(0, 1, 0)), Vec3(0.8f, 0.5f, 0.25f) / kPiF * e);
}

TEST(Lambert, InverseSquareAndCosineLaws) {
  Fixture near(LightingModel::lambert, {point(Vec3(0, 2, 0), 100.0f)});
  Fixture far(LightingModel::lambert, {point(Vec3(0, 4, 0), 100.0f)});
  const Vec3 n(0, 1, 0);
  expect_rel(far.at(Vec3(0), n), near.at(Vec3(0), n) / 4.0f);  // doubling d quarters it
  // Tilting the surface by 60 degrees halves it (cos 60° = 1/2).
  const Vec3 tilted(std::sin(kPiF / 3), std::cos(kPiF / 3), 0);
  expect_rel(near.at(Vec3(0), tilted), near.at(Vec3(0), n) * 0.5f);
  // Facing away: nothing.
  expect_rel(near.at(Vec3(0), -n), Vec3(0.0f));
}

TEST(Lambert, DirectionalLightAndAmbient) {
  Fixture f(LightingModel::lambert, {Light{DirectionalLight{Vec3(0, -1, -1), Vec3(1.0f), 2.0f}}});
  f.context.global_ambient = Vec3(0.5f);
  f.material.front.ambient = Vec3(0.2f);
  // E = 2 at normal incidence; the light comes in at 45 degrees to +Y: cos = 1/√2.
  const Vec3 expected = Vec3(0.2f) * 0.5f + Vec3(0.8f, 0.5f, 0.25f) / kPiF * 2.0f * std::sqrt(0.5f);
  expect_rel(f.at(Vec3(0), Vec3(0, 1, 0)), expected);
}

TEST(Lambert, DisabledLightsAreLeftOut) {
  Light off = point(Vec3(0, 2, 0), 100.0f);
  off.enabled = false;
  Fixture f(LightingModel::lambert, {off});
  EXPECT_TRUE(f.lights.empty());
  expect_rel(f.at(Vec3(0), Vec3(0, 1, 0)), Vec3(0.0f));
}

TEST(Phong, ReflectionVectorSpecular) {
  // Light at (−1, 1, 0)/√2·d, eye on the mirror direction: R·V = 1, so the specular is ρs·I/(πd²).
  const float d = 3.0f;
  const Vec3 light_pos = d * glm::normalize(Vec3(-1, 1, 0));
  Fixture f(LightingModel::phong, {point(light_pos, 200.0f)});
  f.material.front.specular = Vec3(0.5f);
  f.material.front.shininess = 10.0f;
  f.context.eye = 5.0f * glm::normalize(Vec3(1, 1, 0));
  const float irradiance_normal = 200.0f / (4 * kPiF * d * d);  // Φ/(4πd²)
  const float cos_theta = std::sqrt(0.5f);
  const Vec3 diffuse = Vec3(0.8f, 0.5f, 0.25f) / kPiF * cos_theta * irradiance_normal;
  expect_rel(f.at(Vec3(0), Vec3(0, 1, 0)), diffuse + Vec3(0.5f) * irradiance_normal / kPiF);
  // Move the eye 30 degrees off the mirror direction: R·V = cos 30°, specular ∝ cos(30°)^10.
  // The eye at 45° + 30° = 75° from +Y on the mirror side.
  f.context.eye = 5.0f * Vec3(std::sin(kPiF / 4 + kPiF / 6), std::cos(kPiF / 4 + kPiF / 6), 0);
  const float rv = std::cos(kPiF / 6);
  expect_rel(f.at(Vec3(0), Vec3(0, 1, 0)), diffuse + Vec3(0.5f) * std::pow(rv, 10.0f) * irradiance_normal / kPiF, 1e-4f);
}

TEST(BlinnPhong, HalfVectorSpecular) {
  // Light straight above, eye at 60 degrees from the normal: H is at 30 degrees, N·H = cos 30°.
  Fixture f(LightingModel::blinn_phong, {point(Vec3(0, 2, 0), 100.0f)});
  f.material.front.specular = Vec3(1.0f);
  f.material.front.shininess = 8.0f;
  f.context.eye = 4.0f * Vec3(std::sin(kPiF / 3), std::cos(kPiF / 3), 0);
  const float e = 100.0f / (4 * kPiF * 4);
  const Vec3 expected = Vec3(0.8f, 0.5f, 0.25f) / kPiF * e + Vec3(std::pow(std::cos(kPiF / 6), 8.0f)) * e / kPiF;
  expect_rel(f.at(Vec3(0), Vec3(0, 1, 0)), expected, 1e-5f);
}

TEST(BlinnPhong, NoSpecularWhenTheLightIsBehindTheSurface) {
  // N·L < 0 but N·H > 0 (light just below the horizon, eye above): f = 0, so no highlight.
  Fixture f(LightingModel::blinn_phong, {point(Vec3(-2, -0.1f, 0), 100.0f)});
  f.material.front.specular = Vec3(1.0f);
  f.material.front.shininess = 1.0f;
  f.context.eye = Vec3(2, 0.5f, 0);
  expect_rel(f.at(Vec3(0), Vec3(0, 1, 0)), Vec3(0.0f));
}

// ---- the gl model: OpenGL 2.1 §2.14.1 --------------------------------------------------------

GlLight gl_light() {
  GlLight l;
  l.diffuse = Vec3(1.0f, 0.8f, 0.6f);
  l.specular = Vec3(1.0f);
  l.ambient = Vec3(0.1f);
  return l;
}

TEST(GlModel, PositionalLightWithAttenuation) {
  GlLight l = gl_light();
  l.position = Vec4(0, 4, 3, 1);  // d = 5 from the origin; N·L = 4/5
  l.attenuation = Vec3(1.0f, 0.1f, 0.02f);
  Fixture f(LightingModel::gl, {Light{l}});
  f.context.global_ambient = Vec3(0.2f);
  f.context.local_viewer = true;
  f.context.eye = Vec3(0, 4, -3);  // mirror image of the light: V = (0, 0.8, -0.6), H = (0, 1, 0)
  f.material.front.ambient = Vec3(0.3f);
  f.material.front.emission = Vec3(0.01f, 0.02f, 0.03f);
  f.material.front.specular = Vec3(0.2f);
  f.material.front.shininess = 50.0f;
  const float att = 1.0f / (1.0f + 0.1f * 5 + 0.02f * 25);  // = 0.5
  const Vec3 d_m(0.8f, 0.5f, 0.25f);
  const Vec3 expected = Vec3(0.01f, 0.02f, 0.03f) + Vec3(0.3f) * 0.2f +
                        att * (Vec3(0.3f) * 0.1f + 0.8f * d_m * Vec3(1.0f, 0.8f, 0.6f) + 1.0f * Vec3(0.2f));
  expect_rel(f.at(Vec3(0), Vec3(0, 1, 0)), expected);
}

TEST(GlModel, DirectionalLightIgnoresAttenuationAndPositionLength) {
  GlLight l = gl_light();
  l.position = Vec4(0, 10, 10, 0);  // w = 0: toward the light, any length; N·L = 1/√2
  l.attenuation = Vec3(5.0f, 5.0f, 5.0f);  // ignored for w = 0
  Fixture f(LightingModel::gl, {Light{l}});
  f.material.front.specular = Vec3(0.5f);
  f.material.front.shininess = 4.0f;
  // Infinite viewer: V = (0,0,1) in eye space = normalize(eye − target) in world space; here +Z.
  f.context.local_viewer = false;
  f.context.infinite_view = Vec3(0, 0, 1);
  const Vec3 L = glm::normalize(Vec3(0, 1, 1));
  const Vec3 H = glm::normalize(L + Vec3(0, 0, 1));
  const float n_dot_h = H.y;
  const Vec3 expected = Vec3(0.0f) + std::sqrt(0.5f) * Vec3(0.8f, 0.5f, 0.25f) * Vec3(1.0f, 0.8f, 0.6f) +
                        std::pow(n_dot_h, 4.0f) * Vec3(0.5f);
  expect_rel(f.at(Vec3(7, 0, -3), Vec3(0, 1, 0)), expected);  // the same anywhere on the plane
}

TEST(GlModel, LocalViewerChangesTheHighlight) {
  GlLight l = gl_light();
  l.position = Vec4(0, 2, 0, 1);
  Fixture f(LightingModel::gl, {Light{l}});
  f.material.front.diffuse = Vec3(0.0f);
  f.material.front.specular = Vec3(1.0f);
  f.material.front.shininess = 2.0f;
  f.context.eye = Vec3(2, 2, 0);
  f.context.infinite_view = Vec3(0, 1, 0);
  const Vec3 p(0), n(0, 1, 0);
  f.context.local_viewer = false;  // V = (0,1,0): H = (0,1,0), N·H = 1
  expect_rel(f.at(p, n), Vec3(1.0f));
  f.context.local_viewer = true;  // V = (1,1,0)/√2, L = (0,1,0): N·H = cos 22.5°
  expect_rel(f.at(p, n), Vec3(std::pow(std::cos(kPiF / 8), 2.0f)));
}

TEST(GlModel, SpotLightConeAndExponent) {
  GlLight l = gl_light();
  l.ambient = Vec3(0.0f);
  l.specular = Vec3(0.0f);
  l.position = Vec4(0, 1, 0, 1);
  l.spot_direction = Vec3(0, -1, 0);
  l.spot_cutoff = 30.0f;
  l.spot_exponent = 4.0f;
  Fixture f(LightingModel::gl, {Light{l}});
  const Vec3 n(0, 1, 0);
  // Straight below: −L·ŝ = 1, spot = 1, N·L = 1.
  expect_rel(f.at(Vec3(0), n), Vec3(0.8f, 0.5f, 0.25f) * Vec3(1.0f, 0.8f, 0.6f));
  // At 20 degrees off the axis: spot = cos(20°)^4, N·L = cos 20°.
  const float t = std::tan(20.0f * kPiF / 180);
  const float c = std::cos(20.0f * kPiF / 180);
  expect_rel(f.at(Vec3(t, 0, 0), n), std::pow(c, 4.0f) * c * Vec3(0.8f, 0.5f, 0.25f) * Vec3(1.0f, 0.8f, 0.6f), 1e-4f);
  // At 35 degrees: outside the cone.
  expect_rel(f.at(Vec3(std::tan(35.0f * kPiF / 180), 0, 0), n), Vec3(0.0f));
}

TEST(Models, GlIsBlinnPhongClampedWithOpenGlsViewer) {
  // The same light and material under both: equal below 1 with the local viewer; gl clamps above 1.
  GlLight l = gl_light();
  l.position = Vec4(1, 3, 2, 1);
  l.attenuation = Vec3(1.0f, 0.2f, 0.05f);
  for (LightingModel model : {LightingModel::gl, LightingModel::blinn_phong}) {
    Fixture f(model, {Light{l}});
    f.context.local_viewer = true;
    f.material.front.specular = Vec3(0.4f);
    f.material.front.shininess = 12.0f;
    const Vec3 c = f.at(Vec3(0.2f, 0, 0.1f), glm::normalize(Vec3(0.1f, 1, 0)));
    static Vec3 first = c;
    expect_rel(c, first);
    EXPECT_LT(max_component(c), 1.0f);
  }
}

TEST(Models, AGlLightGivesTheSameDiffuseUnderLambert) {
  // A legacy light of diffuse colour 1 straight above: ρd under both models.
  GlLight l = gl_light();
  l.ambient = Vec3(0.0f);
  l.position = Vec4(0, 1, 0, 0);
  Fixture gl(LightingModel::gl, {Light{l}});
  Fixture lambert(LightingModel::lambert, {Light{l}});
  expect_rel(gl.at(Vec3(0), Vec3(0, 1, 0)), Vec3(0.8f, 0.5f, 0.25f) * Vec3(1.0f, 0.8f, 0.6f));
  expect_rel(lambert.at(Vec3(0), Vec3(0, 1, 0)), gl.at(Vec3(0), Vec3(0, 1, 0)));
}

TEST(GlModel, ColourIsClampedToOne) {
  GlLight l = gl_light();
  l.position = Vec4(0, 1, 0, 0);
  l.diffuse = Vec3(5.0f);
  Fixture f(LightingModel::gl, {Light{l}});
  expect_rel(f.at(Vec3(0), Vec3(0, 1, 0)), Vec3(1.0f));
  // The radiometric models do not clamp.
  Fixture g(LightingModel::lambert, {Light{DirectionalLight{Vec3(0, -1, 0), Vec3(1.0f), 50.0f}}});
  EXPECT_GT(g.at(Vec3(0), Vec3(0, 1, 0)).x, 1.0f);
}

TEST(GlModel, TwoSidedUsesTheBackMaterialAndFlippedNormal) {
  GlLight l = gl_light();
  l.ambient = Vec3(0.0f);
  l.specular = Vec3(0.0f);
  l.position = Vec4(0, -1, 0, 0);  // below the surface
  Fixture f(LightingModel::gl, {Light{l}});
  f.material.back.diffuse = Vec3(0.0f, 0.0f, 0.5f);
  const Vec3 n(0, 1, 0);
  // One-sided (OpenGL's default): a back face keeps the front material and the unflipped normal: dark.
  expect_rel(f.at(Vec3(0), n, false), Vec3(0.0f));
  f.context.two_sided = true;
  expect_rel(f.at(Vec3(0), n, false), Vec3(0.0f, 0.0f, 0.5f) * Vec3(1.0f, 0.8f, 0.6f));
  // A front face is unaffected by two-sided lighting.
  expect_rel(f.at(Vec3(0), n, true), Vec3(0.0f));
}

TEST(SceneLights, PointSpotAndDirectionalMapToGlParameters) {
  const ShadingLight p = to_shading_light(Light{PointLight{Vec3(1, 2, 3), 4 * kPiF, Vec3(0.5f)}});
  EXPECT_EQ(p.position, Vec4(1, 2, 3, 1));
  expect_rel(p.diffuse, Vec3(0.5f / kPiF));  // I/π, I = Φ/4π
  EXPECT_EQ(p.attenuation, Vec3(0, 0, 1));
  const ShadingLight s = to_shading_light(Light{SpotLight{Vec3(0), Vec3(0, -2, 0), 100.0f, Vec3(1.0f), 60.0f, 3.0f}});
  EXPECT_NEAR(s.spot_cos_cutoff, 0.5f, 1e-6f);
  EXPECT_EQ(s.spot_direction, Vec3(0, -1, 0));
  const ShadingLight d = to_shading_light(Light{DirectionalLight{Vec3(0, 0, -3), Vec3(1.0f), 2.0f}});
  EXPECT_EQ(d.position, Vec4(0, 0, 1, 0));  // toward the light
  expect_rel(d.diffuse, Vec3(2.0f / kPiF));  // E/π
}

}  // namespace
