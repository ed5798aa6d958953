// tests/tools/explain_test.cpp — `explain` against the render: on every built-in scene, every lighting model
// × shading model, raster and ray, random pixels explain to the value render() wrote (float: the terms add up
// to it within 1e-6 relative; the 8-bit value exactly), and what is explained is what the picture shows.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shadelab/core/error.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/tools/explain.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

constexpr LightingModel kLighting[] = {LightingModel::lambert, LightingModel::phong, LightingModel::blinn_phong,
                                       LightingModel::gl,      LightingModel::none,  LightingModel::toon,
                                       LightingModel::gooch};
constexpr ShadingModel kShading[] = {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong};
constexpr Backend kBackends[] = {Backend::raster, Backend::ray};

// The batched SIMD shading against scalar shade(), as the raster batch tests hold it (phong_fragment_batch_test).
constexpr float kBatchAgreement = 1e-5f;

// |a − b| ≤ 1e-6·max(|a|, |b|), with a floor of 1e-6 of the pixel's brightest channel: a channel near 0
// beside a bright one carries the bright one's rounding.
void expect_close(Vec3 explained, Vec3 rendered, const std::string& what, float relative = 1e-6f) {
  const float scale = std::max({std::abs(rendered.x), std::abs(rendered.y), std::abs(rendered.z), 1e-3f});
  for (int c = 0; c < 3; ++c) {
    const float tolerance = relative * std::max({std::abs(explained[c]), std::abs(rendered[c]), scale});
    EXPECT_NEAR(explained[c], rendered[c], tolerance) << what << " channel " << c;
  }
}

std::array<std::uint8_t, 3> png_value(Vec3 linear_radiance, const RenderSettings& settings) {
  Image one(1, 1, linear_radiance);
  const Image encoded = apply_encoding(one, encode_settings(settings));
  return {quantize_8bit(encoded.pixels[0].x), quantize_8bit(encoded.pixels[0].y), quantize_8bit(encoded.pixels[0].z)};
}

// Random pixels, and as many on the scene as off it: the middle rows hit something in every built-in.
std::vector<PixelCoord> pick_pixels(std::mt19937& random, int width, int height, int count) {
  std::uniform_int_distribution<int> x(0, width - 1), y(0, height - 1), middle_y(height / 3, 2 * height / 3);
  std::vector<PixelCoord> pixels;
  for (int i = 0; i < count; ++i) pixels.push_back({x(random), i % 2 == 0 ? y(random) : middle_y(random)});
  return pixels;
}

// Holds every explained pixel of `settings` to render(scene, settings); returns how many were hits.
int check_against_render(const Scene& scene, RenderSettings settings, std::mt19937& random, const std::string& what) {
  const Image image = render(scene, settings);
  const std::vector<PixelCoord> pixels = pick_pixels(random, settings.width, settings.height, 12);
  const std::vector<PixelExplanation> explained = explain_pixels(scene, settings, pixels);
  int hits = 0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const PixelExplanation& e = explained[i];
    const Vec3 rendered = image.at(pixels[i].x, pixels[i].y);
    const std::string where = what + " pixel " + std::to_string(pixels[i].x) + "," + std::to_string(pixels[i].y);
    EXPECT_EQ(e.pixel.x, pixels[i].x);
    EXPECT_EQ(e.radiance, rendered) << where;  // the value the render wrote, bit for bit
    expect_close(e.explained, rendered, where + " (the terms' sum)");
    EXPECT_EQ(e.srgb8, png_value(rendered, settings)) << where;
    if (!e.hit) {
      EXPECT_EQ(rendered, settings.background) << where;
      continue;
    }
    ++hits;
    EXPECT_FALSE(e.textured) << where;  // no built-in has maps: every hit is broken down
    EXPECT_EQ(e.at_point.has_value(), settings.shading != ShadingModel::gouraud && !(settings.shading == ShadingModel::flat &&
                                                                                     is_opengl_model(settings.lighting)))
        << where;
    for (const VertexExplanation& v : e.vertices) {
      if (v.rendered) expect_close(v.colour, *v.rendered, where + " vertex " + std::to_string(v.index));
      expect_close(v.lighting.colour, v.colour, where + " vertex terms " + std::to_string(v.index), kBatchAgreement);
    }
    // The scalar terms against the render's own evaluation (the SIMD shading's contract, shade_batch.hpp).
    if (e.at_point && e.lit_where != LitWhere::vertices)
      expect_close(e.at_point->colour, e.explained, where + " (scalar terms)", kBatchAgreement);
    if (e.at_point) {  // the printed contributions add up to the sum
      Vec3 sum = e.at_point->emission + e.at_point->global_ambient;
      for (const LightBreakdown& l : e.at_point->lights) sum += l.contribution;
      if (settings.lighting != LightingModel::none) expect_close(sum, e.at_point->sum, where + " (contributions)");
    }
  }
  return hits;
}

TEST(Explain, EveryBuiltInSceneLightingAndShadingModelAndBackEndExplainsTheRenderedValue) {
  std::mt19937 random(2026);
  for (const std::string& name : builtin_scene_names()) {
    const Scene scene = make_builtin_scene(name);
    int hits = 0;
    for (Backend backend : kBackends)
      for (LightingModel lighting : kLighting)
        for (ShadingModel shading : kShading) {
          RenderSettings s = scene.settings;
          s.width = 96;
          s.height = 72;
          s.backend = backend;
          s.lighting = lighting;
          s.shading = shading;
          hits += check_against_render(scene, s,random,
                                       name + " " + std::string(to_string(backend)) + " " + std::string(to_string(lighting)) +
                                           " " + std::string(to_string(shading)));
        }
    EXPECT_GT(hits, 100) << name << ": most of the sampled pixels should be on the scene";
  }
}

TEST(Explain, ShadowsTwoSidedLightingAndExposureAreExplainedToo) {
  std::mt19937 random(7);
  for (const std::string& name : {std::string("showcase"), std::string("cornell")}) {
    const Scene scene = make_builtin_scene(name);
    for (Backend backend : kBackends)
      for (LightingModel lighting : {LightingModel::blinn_phong, LightingModel::gl})
        for (ShadingModel shading : kShading) {
          RenderSettings s = scene.settings;
          s.width = 80;
          s.height = 60;
          s.backend = backend;
          s.lighting = lighting;
          s.shading = shading;
          s.shadows = true;
          s.two_sided = true;
          s.exposure = 0.5f;
          check_against_render(scene, s, random, name + " shadows " + std::string(to_string(backend)) + " " +
                                                     std::string(to_string(lighting)) + " " + std::string(to_string(shading)));
        }
  }
}

// A sphere over a floor, both with a diffuse map (tests/data) and a bump map of ripples written here.
Scene bumpy_scene() {
  const std::string heights = (test::output_dir() / "ripples.png").string();
  Image ripples(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) ripples.at(x, y) = Vec3(0.5f + 0.5f * std::sin(0.8f * static_cast<float>(x + 2 * y)));
  write_image(heights, ripples, EncodeSettings{0.0f, OutputEncoding::linear});
  Scene scene = make_builtin_scene("spheres");
  scene.meshes = {make_sphere(1.0f, 24, 12), make_plane(Vec2(6.0f))};
  Material m;
  m.name = "bumpy";
  m.front.specular = Vec3(0.5f);
  m.front.shininess = 24.0f;
  m.front.diffuse_map = test::data_path("models/textures/red.png").string();
  m.front.bump_map = heights;
  m.front.bump_scale = 0.05f;
  m.back = m.front;
  scene.materials = {m};
  scene.objects = {Object{0, 0, Mat4(1.0f)}, Object{1, 0, translate(Vec3(0.0f, -1.0f, 0.0f))}};
  scene.camera.eye = Vec3(0.0f, 1.5f, 5.0f);
  scene.camera.target = Vec3(0.0f);
  return scene;
}

TEST(Explain, TexturedAndBumpMappedPixelsUnderPhongShadingAreExplainedTermByTerm) {
  std::mt19937 random(11);
  const Scene scene = bumpy_scene();
  int bumped = 0;
  for (Backend backend : kBackends)
    for (bool shadows : {false, true}) {
      RenderSettings s = scene.settings;
      s.width = 80;
      s.height = 60;
      s.backend = backend;
      s.shading = ShadingModel::phong;
      s.shadows = shadows;
      const Image image = render(scene, s);
      const std::vector<PixelCoord> pixels = pick_pixels(random, s.width, s.height, 16);
      for (const PixelExplanation& e : explain_pixels(scene, s, pixels)) {
        const std::string where = std::string(to_string(backend)) + (shadows ? " shadows" : "") + " pixel " +
                                  std::to_string(e.pixel.x) + "," + std::to_string(e.pixel.y);
        EXPECT_EQ(e.radiance, image.at(e.pixel.x, e.pixel.y)) << where;
        expect_close(e.explained, e.radiance, where);  // the textured shaders are scalar: the same sum
        if (!e.hit) continue;
        ASSERT_TRUE(e.textured && e.at_point && e.mapped_normal) << where;
        EXPECT_EQ(*e.mapped_normal, e.at_point->normal) << where;  // the lit normal is the mapped one
        if (e.interpolated_normal && glm::dot(*e.mapped_normal, glm::normalize(*e.interpolated_normal)) < 0.9999f) ++bumped;
      }
    }
  EXPECT_GT(bumped, 0) << "the bump map should tilt some raster pixels' normals";
}

TEST(Explain, ABackgroundPixelSaysSoAndGivesTheBackground) {
  Scene scene = make_builtin_scene("spheres");
  RenderSettings s = scene.settings;
  s.width = 64;
  s.height = 48;
  s.background = Vec3(0.25f, 0.5f, 0.125f);
  const PixelExplanation e = explain_pixel(scene, s, {0, 0});
  ASSERT_FALSE(e.hit);
  EXPECT_EQ(e.radiance, s.background);
  EXPECT_NE(explanation_text(e, scene).find("background"), std::string::npos);
}

TEST(Explain, PhongShadingAtAPixelNamesTheTermsOfTheSum) {
  const Scene scene = make_builtin_scene("showcase");
  RenderSettings s = scene.settings;
  s.width = 160;
  s.height = 120;
  const PixelExplanation e = explain_pixel(scene, s, {80, 60});  // the red sphere, in the middle
  ASSERT_TRUE(e.hit);
  ASSERT_TRUE(e.at_point);
  EXPECT_EQ(e.material, "red plastic");
  EXPECT_EQ(e.lit_where, LitWhere::pixel);
  ASSERT_EQ(e.at_point->lights.size(), 3u);
  for (const LightBreakdown& l : e.at_point->lights) {
    // A scene point light: att = 1/d², no cone; the diffuse term is ρd·max(N·L,0)·d_l·att.
    EXPECT_FLOAT_EQ(l.attenuation, 1.0f / (l.incidence.distance * l.incidence.distance));
    EXPECT_EQ(l.spot, 1.0f);
    EXPECT_FLOAT_EQ(l.terms.n_dot_l, glm::dot(e.at_point->normal, l.incidence.to_light));
  }
  const std::string text = explanation_text(e, scene);
  for (const char* needle : {"N.L", "N.H", "attenuation", "sum", "8 bits", "sRGB"})
    EXPECT_NE(text.find(needle), std::string::npos) << needle;
}

TEST(Explain, RefusesThePathTracerAntiAliasingAndPixelsOutsideTheImage) {
  const Scene scene = make_builtin_scene("spheres");
  RenderSettings s = scene.settings;
  s.width = 32;
  s.height = 24;
  RenderSettings path = s;
  path.backend = Backend::path;
  EXPECT_THROW(explain_pixel(scene, path, {1, 1}), InputError);
  RenderSettings aa = s;
  aa.samples = 4;
  EXPECT_THROW(explain_pixel(scene, aa, {1, 1}), InputError);
  EXPECT_THROW(explain_pixel(scene, s, {32, 0}), InputError);
  EXPECT_THROW(explain_pixel(scene, s, {0, -1}), InputError);
}

}  // namespace
}  // namespace shadelab
