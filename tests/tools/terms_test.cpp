// tests/tools/terms_test.cpp — per-term images: the lighting terms add up to the beauty image under every
// back end, lighting and shading model (before the clamp for gl), and the geometry terms hold what a
// pixel centre sees, by hand-computed values.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/tools/terms.hpp"

namespace shadelab {
namespace {

// A coarse sphere over a floor, a material with all four colours and two point lights (and, for the gl
// model, two gl lights with ambient colours).
Scene term_scene(LightingModel lighting) {
  Scene s;
  s.name = "terms";
  s.camera.eye = Vec3(0.3f, 1.4f, 4.0f);
  s.camera.target = Vec3(0.0f, -0.2f, 0.0f);
  s.settings.width = 40;
  s.settings.height = 30;
  s.settings.lighting = lighting;
  s.settings.ambient = Vec3(0.25f, 0.2f, 0.15f);
  Material m;
  m.front.ambient = Vec3(0.3f, 0.2f, 0.1f);
  m.front.diffuse = Vec3(0.7f, 0.5f, 0.3f);
  m.front.specular = Vec3(0.6f, 0.6f, 0.5f);
  m.front.emission = Vec3(0.05f, 0.0f, 0.02f);
  m.front.shininess = 20.0f;
  m.back = m.front;
  s.materials = {m};
  s.meshes = {make_sphere(1.0f, 12, 6), make_plane(Vec2(6.0f), 3, 3)};
  s.objects = {Object{0, 0, Mat4(1.0f)}, Object{1, 0, translate(Vec3(0.0f, -1.0f, 0.0f))}};
  if (lighting == LightingModel::gl) {
    GlLight a;
    a.position = Vec4(2.0f, 3.0f, 2.0f, 1.0f);
    a.ambient = Vec3(0.1f);
    a.diffuse = Vec3(2.0f, 1.8f, 1.6f);  // GL takes light colours above 1
    a.specular = Vec3(1.0f);
    GlLight b = a;
    b.position = Vec4(-1.0f, 1.0f, 1.0f, 0.0f);
    b.diffuse = Vec3(0.6f, 0.7f, 0.9f);
    b.specular = Vec3(0.5f);
    s.lights = {Light{a}, Light{b}};
  } else {
    s.lights = {Light{PointLight{Vec3(2.0f, 3.0f, 2.0f), 300.0f, Vec3(1.0f, 0.9f, 0.8f)}},
                Light{PointLight{Vec3(-2.5f, 2.0f, 1.0f), 150.0f, Vec3(0.6f, 0.7f, 1.0f)}}};
  }
  return s;
}

const Image& term(const std::vector<TermImage>& terms, const std::string& name) {
  for (const TermImage& t : terms)
    if (t.name == name) return t.image;
  ADD_FAILURE() << "no term " << name;
  static const Image none;
  return none;
}

Image sum_of(const std::vector<TermImage>& terms, const std::vector<std::string>& names) {
  Image sum(terms.front().image.width, terms.front().image.height);
  for (const std::string& n : names) {
    const Image& t = term(terms, n);
    for (std::size_t i = 0; i < sum.pixels.size(); ++i) sum.pixels[i] += t.pixels[i];
  }
  return sum;
}

float brightest(const Image& image) {
  float m = 0.0f;
  for (const Vec3& p : image.pixels) m = std::max(m, max_component(p));
  return m;
}

// Every channel of every pixel within 2·10^-6 of `expected` (relative to its size): float sums in
// another order.
::testing::AssertionResult same_image(const Image& actual, const Image& expected) {
  if (actual.pixels.size() != expected.pixels.size()) return ::testing::AssertionFailure() << "sizes differ";
  for (std::size_t i = 0; i < actual.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float a = actual.pixels[i][c], e = expected.pixels[i][c];
      if (!(std::abs(a - e) <= 2e-6f * std::max(1.0f, std::abs(e))))
        return ::testing::AssertionFailure() << "pixel " << i % actual.width << "," << i / actual.width << " channel "
                                             << c << ": " << a << " vs " << e;
    }
  return ::testing::AssertionSuccess();
}

const std::vector<TermRequest> kLightingTerms{{TermKind::ambient}, {TermKind::diffuse}, {TermKind::specular},
                                              {TermKind::emission}, {TermKind::light, 0}, {TermKind::light, 1}};

TEST(Terms, AmbientDiffuseSpecularAndEmissionSumToTheBeauty) {
  for (LightingModel lighting : {LightingModel::lambert, LightingModel::phong, LightingModel::blinn_phong})
    for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong})
      for (Backend backend : {Backend::raster, Backend::ray}) {
        SCOPED_TRACE(std::string(to_string(lighting)) + " " + std::string(to_string(shading)) + " " +
                     std::string(to_string(backend)));
        Scene scene = term_scene(lighting);
        RenderSettings s = scene.settings;
        s.shading = shading;
        s.backend = backend;
        const std::vector<TermImage> terms = render_terms(scene, s, kLightingTerms);
        for (const char* name : {"ambient", "diffuse", "emission"}) EXPECT_GT(brightest(term(terms, name)), 0.01f) << name;
        if (lighting != LightingModel::lambert) EXPECT_GT(brightest(term(terms, "specular")), 0.01f);
        else EXPECT_EQ(brightest(term(terms, "specular")), 0.0f) << "Lambert has no specular term";
        EXPECT_TRUE(same_image(sum_of(terms, {"ambient", "diffuse", "specular", "emission"}), render(scene, s)));
      }
}

// Radiometric lights have no ambient colour: ambient is ρa·A alone, and the lights add up the rest.
TEST(Terms, EachLightPlusAmbientAndEmissionSumToTheBeauty) {
  for (Backend backend : {Backend::raster, Backend::ray}) {
    Scene scene = term_scene(LightingModel::blinn_phong);
    RenderSettings s = scene.settings;
    s.backend = backend;
    s.samples = 4;  // the box filter is linear too
    const std::vector<TermImage> terms = render_terms(scene, s, kLightingTerms);
    EXPECT_GT(brightest(term(terms, "light0")), 0.05f);
    EXPECT_GT(brightest(term(terms, "light1")), 0.05f);
    EXPECT_FALSE(same_image(term(terms, "light0"), term(terms, "light1")));
    EXPECT_TRUE(same_image(sum_of(terms, {"light0", "light1", "ambient", "emission"}), render(scene, s)));
  }
}

TEST(Terms, ADisabledLightAddsNothing) {
  Scene scene = term_scene(LightingModel::phong);
  scene.lights[1].enabled = false;
  const std::vector<TermRequest> which{{TermKind::light, 1}};
  EXPECT_EQ(brightest(render_terms(scene, scene.settings, which)[0].image), 0.0f);
}

TEST(Terms, TheBackgroundIsInNoTerm) {
  Scene scene = term_scene(LightingModel::phong);
  scene.camera.target = Vec3(0.0f, 2.0f, 0.0f);  // the top rows see the sky
  scene.settings.background = Vec3(1.0f, 0.0f, 0.0f);
  EXPECT_EQ(render(scene, scene.settings).at(0, 0), Vec3(1.0f, 0.0f, 0.0f));
  for (const TermImage& t : render_terms(scene, scene.settings, kLightingTerms))
    EXPECT_EQ(t.image.at(0, 0), Vec3(0.0f)) << t.name;
}

// gl clamps each lit colour; its terms are taken before the clamp, and their sum clamped is the beauty
// wherever the clamp is per pixel.
TEST(Terms, GlTermsAreBeforeTheClampAndTheirClampedSumIsTheBeauty) {
  for (ShadingModel shading : {ShadingModel::phong, ShadingModel::flat})
    for (Backend backend : {Backend::raster, Backend::ray}) {
      SCOPED_TRACE(std::string(to_string(shading)) + " " + std::string(to_string(backend)));
      Scene scene = term_scene(LightingModel::gl);
      RenderSettings s = scene.settings;
      s.shading = shading;
      s.backend = backend;
      const std::vector<TermImage> terms = render_terms(scene, s, kLightingTerms);
      Image sum = sum_of(terms, {"ambient", "diffuse", "specular", "emission"});
      EXPECT_GT(brightest(sum), 1.2f) << "the scene is bright enough for the clamp to bite";
      EXPECT_GT(brightest(term(terms, "diffuse")), 1.0f) << "a term alone is not clamped";
      for (Vec3& p : sum.pixels) p = glm::clamp(p, Vec3(0.0f), Vec3(1.0f));
      EXPECT_TRUE(same_image(sum, render(scene, s)));
    }
}

// Under Gouraud OpenGL clamps each vertex before interpolating: the beauty is at most the clamped sum.
TEST(Terms, GlGouraudBeautyIsAtMostTheClampedSum) {
  Scene scene = term_scene(LightingModel::gl);
  RenderSettings s = scene.settings;
  s.shading = ShadingModel::gouraud;
  const std::vector<TermImage> terms = render_terms(scene, s, kLightingTerms);
  const Image sum = sum_of(terms, {"ambient", "diffuse", "specular", "emission"});
  const Image beauty = render(scene, s);
  int equal = 0;
  for (std::size_t i = 0; i < sum.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float clamped = std::clamp(sum.pixels[i][c], 0.0f, 1.0f);
      EXPECT_LE(beauty.pixels[i][c], clamped + 2e-6f) << i;
      equal += std::abs(beauty.pixels[i][c] - clamped) <= 2e-6f;
    }
  EXPECT_GT(equal, static_cast<int>(sum.pixels.size()));  // most of them exactly (the unclamped triangles)
}

TEST(Terms, UnlitPictureIsTheDiffuseTermAlone) {
  Scene scene = term_scene(LightingModel::none);
  const std::vector<TermImage> terms = render_terms(scene, scene.settings, kLightingTerms);
  EXPECT_TRUE(same_image(term(terms, "diffuse"), render(scene, scene.settings)));
  for (const char* name : {"ambient", "specular", "emission", "light0", "light1"})
    EXPECT_EQ(brightest(term(terms, name)), 0.0f) << name;
}

// A 2 × 2 floor seen from straight above by an orthographic camera as wide as it: pixel (x, y) of a
// 16 × 16 picture sees the point of uv ((x + ½)/16, (y + ½)/16), normal +Y, at depth 5.
Scene floor_from_above() {
  Scene s;
  s.camera.projection_type = Projection::orthographic;
  s.camera.eye = Vec3(0.0f, 5.0f, 0.0f);
  s.camera.target = Vec3(0.0f);
  s.camera.up = Vec3(0.0f, 0.0f, -1.0f);
  s.camera.height = 2.0f;
  s.settings.width = s.settings.height = 16;
  s.materials = {Material{}};
  s.meshes = {make_plane(Vec2(2.0f), 1, 1)};
  s.objects = {Object{0, 0, Mat4(1.0f)}};
  return s;
}

TEST(Terms, GeometryOfAFloorSeenFromAbove) {
  for (Backend backend : {Backend::raster, Backend::ray}) {
    SCOPED_TRACE(std::string(to_string(backend)));
    Scene scene = floor_from_above();
    RenderSettings s = scene.settings;
    s.backend = backend;
    const std::vector<TermRequest> which{{TermKind::normal}, {TermKind::uv}, {TermKind::depth}};
    const std::vector<TermImage> terms = render_terms(scene, s, which);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        EXPECT_NEAR(glm::length(term(terms, "normal").at(x, y) - Vec3(0.5f, 1.0f, 0.5f)), 0.0f, 1e-6f);
        EXPECT_NEAR(term(terms, "uv").at(x, y).x, (x + 0.5f) / 16.0f, 1e-5f) << x << "," << y;
        EXPECT_NEAR(term(terms, "uv").at(x, y).y, (y + 0.5f) / 16.0f, 1e-5f) << x << "," << y;
        EXPECT_EQ(term(terms, "depth").at(x, y), Vec3(0.0f)) << "one depth everywhere: all at the nearest";
      }
    EXPECT_NE(terms[2].note.find("0 = 5,"), std::string::npos) << terms[2].note;
    const GeometryBuffers g = render_geometry_buffers(scene, s);
    for (float d : g.depth) EXPECT_NEAR(d, 5.0f, 1e-5f);
  }
}

// A unit sphere seen from (0, 0, 5): the nearest point is its vertex (0, 0, 1), at depth 4.
TEST(Terms, DepthOfASphereAndTheBackEndsAgree) {
  Scene scene = floor_from_above();
  scene.camera = Camera{};
  scene.camera.eye = Vec3(0.0f, 0.0f, 5.0f);
  scene.meshes = {make_sphere(1.0f, 64, 32)};
  scene.settings.width = scene.settings.height = 33;
  RenderSettings raster = scene.settings, ray = scene.settings;
  ray.backend = Backend::ray;
  const GeometryBuffers a = render_geometry_buffers(scene, raster), b = render_geometry_buffers(scene, ray);
  EXPECT_NEAR(a.depth[a.normal.index(16, 16)], 4.0f, 1e-3f);
  EXPECT_NEAR(b.depth[b.normal.index(16, 16)], 4.0f, 1e-3f);
  EXPECT_TRUE(std::isinf(a.depth[0]) && std::isinf(b.depth[0])) << "the corner sees nothing";
  std::size_t hits = 0, agree = 0;
  for (std::size_t i = 0; i < a.depth.size(); ++i) {
    if (std::isinf(a.depth[i]) || std::isinf(b.depth[i])) continue;
    ++hits;
    agree += std::abs(a.depth[i] - b.depth[i]) < 1e-4f && glm::length(a.normal.pixels[i] - b.normal.pixels[i]) < 1e-4f;
  }
  EXPECT_GT(hits, 100u);
  EXPECT_EQ(agree, hits);
  float nearest = 0, farthest = 0;
  const Image shown = normalised_depth(a, nearest, farthest);
  EXPECT_NEAR(nearest, 4.0f, 1e-3f);
  EXPECT_GT(farthest, 4.5f);  // the silhouette of the true sphere is at depth 4.8
  EXPECT_EQ(shown.at(0, 0), Vec3(1.0f)) << "the background reads as the far plane";
}

TEST(Terms, ParsesTheAovList) {
  const Scene scene = term_scene(LightingModel::phong);
  const std::vector<TermRequest> expected{{TermKind::diffuse}, {TermKind::light, 0}, {TermKind::light, 1}, {TermKind::normal}};
  EXPECT_EQ(parse_term_list("diffuse,lights=0,1,normal", scene), expected);
  EXPECT_EQ(parse_term_list("lights", scene).size(), 2u);
  EXPECT_EQ(all_terms(scene).size(), 9u);
  EXPECT_EQ(term_name({TermKind::light, 1}), "light1");
  for (const char* bad : {"glossy", "diffuse,,normal", "lights=2", "lights=-1", "lights=x", ""})
    EXPECT_THROW(parse_term_list(bad, scene), InputError) << bad;
}

TEST(Terms, ThePathTracerHasNoTerms) {
  Scene scene = term_scene(LightingModel::phong);
  RenderSettings s = scene.settings;
  s.backend = Backend::path;
  EXPECT_THROW(render_terms(scene, s, kLightingTerms), InputError);
}

}  // namespace
}  // namespace shadelab
