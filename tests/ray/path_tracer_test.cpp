// tests/ray/path_tracer_test.cpp — the path tracer: furnace, direct lighting, determinism, progress.
//
// Owns: tests of include/shadelab/ray/path_tracer.hpp. Must not touch: library code.
#include <gtest/gtest.h>

#include <cmath>

#include "ray_test_helpers.hpp"
#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shadelab/scene/load.hpp"

namespace {

using namespace shadelab;
using namespace shadelab::ray_test;

// The camera at the centre of a closed sphere of albedo ρ (diffuse only) emitting Le everywhere:
// L = Le + ρ·L everywhere, so L = Le/(1 − ρ) — for any closed surface, tessellated or not. The
// sphere's faces point outward, so its inside is its back: two-sided, it emits there too.
Scene furnace(float albedo, float emission) {
  Scene s = small_scene(16, 16);
  s.camera.eye = Vec3(0.0f);
  s.camera.target = Vec3(0.3f, 0.2f, -1.0f);
  s.camera.fov_y = 90.0f;
  s.camera.near = 1e-3f;
  s.settings.shading = ShadingModel::flat;  // geometric normals: the BRDF conserves energy exactly
  s.settings.max_depth = 1000;              // only Russian roulette ends paths (unbiased)
  s.settings.two_sided = true;
  add_object(s, make_sphere(1.0f, 24, 12), add_material(s, Vec3(albedo), Vec3(0.0f), 1.0f, Vec3(emission)),
             rotate(20.0f, Vec3(1, 0, 1)));
  return s;
}

double rms_error(const Image& image, double expected) {
  double sum = 0.0;
  for (const Vec3& p : image.pixels)
    for (int c = 0; c < 3; ++c) sum += (p[c] - expected) * (p[c] - expected);
  return std::sqrt(sum / (3.0 * static_cast<double>(image.pixels.size())));
}

double mean(const Image& image) {
  double sum = 0.0;
  for (const Vec3& p : image.pixels) sum += (p.r + p.g + p.b) / 3.0;
  return sum / static_cast<double>(image.pixels.size());
}

TEST(PathTracer, FurnaceConvergesToLeOverOneMinusAlbedoAtOneOverSqrtSpp) {
  Scene s = furnace(0.5f, 1.0f);
  const double expected = 1.0 / (1.0 - 0.5);
  s.settings.samples_per_pixel = 16;
  const PathResult low = render_path(s, s.settings);
  s.settings.samples_per_pixel = 256;
  s.settings.seed = 99;
  const PathResult high = render_path(s, s.settings);
  const double rms_low = rms_error(low.image, expected), rms_high = rms_error(high.image, expected);
  std::printf("[ furnace  ] mean %.4f (16 spp), %.4f (256 spp), expected %.4f; RMS error %.4f (16 spp), %.4f (256 spp), "
              "ratio %.2f; %.0f samples/s\n",
              mean(low.image), mean(high.image), expected, rms_low, rms_high, rms_low / rms_high,
              high.stats.samples_per_second);
  RecordProperty("rms_16", std::to_string(rms_low));
  RecordProperty("rms_256", std::to_string(rms_high));
  EXPECT_NEAR(mean(high.image), expected, 0.01 * expected);  // the image mean: many pixels, little noise
  EXPECT_GT(rms_low / rms_high, 2.5);
  EXPECT_LT(rms_low / rms_high, 6.0);
  EXPECT_EQ(high.stats.samples_per_pixel, 256);
  EXPECT_GT(high.stats.samples_per_second, 0.0);
  EXPECT_GT(high.stats.rays, 0u);
}

// Emission is one-sided. Without two_sided the outward-facing sphere emits nothing inward (black);
// mirrored, its triangles wind the other way, their fronts face the centre, and the furnace is back.
TEST(PathTracer, FurnaceWithInwardFacesAndOneSidedEmission) {
  Scene s = furnace(0.5f, 1.0f);
  s.settings.two_sided = false;
  s.settings.samples_per_pixel = 64;
  EXPECT_EQ(mean(render_path(s, s.settings).image), 0.0) << "outward faces emit nothing inward";
  s.objects[0].transform = s.objects[0].transform * scale(Vec3(-1.0f, 1.0f, 1.0f));
  EXPECT_NEAR(mean(render_path(s, s.settings).image), 2.0, 0.02);
}

// A floor and a sphere under a point light, a spot light, a directional and a gl light, ambient 0,
// diffuse only, shadows on: max_depth 1 (direct lighting) is the lambert model exactly, so the
// path tracer's pixel averages must match the ray caster's — which, to average over the same pixel
// area as the path tracer's jittered samples, renders 4×4 times larger and is box-filtered down.
TEST(PathTracer, DirectLightingEqualsTheRayCastersLambert) {
  Scene s = small_scene(64, 48);
  s.camera.eye = Vec3(0.0f, 2.2f, 3.5f);
  s.camera.target = Vec3(0.0f, 0.3f, 0.0f);
  s.camera.fov_y = 50.0f;
  s.settings.lighting = LightingModel::lambert;
  s.settings.shading = ShadingModel::phong;
  s.settings.shadows = true;
  s.settings.background = Vec3(0.0f);
  add_object(s, make_plane(Vec2(20.0f), 4, 4), add_material(s, Vec3(0.7f, 0.6f, 0.5f)));
  add_object(s, make_sphere(0.5f, 48, 24), add_material(s, Vec3(0.2f, 0.5f, 0.8f)), translate(Vec3(0.3f, 0.5f, 0.0f)));
  add_point_light(s, Vec3(-1.5f, 3.0f, 1.0f), 300.0f, Vec3(1.0f, 0.9f, 0.8f));
  s.lights.push_back(Light{SpotLight{Vec3(1.5f, 2.5f, 1.5f), Vec3(-0.5f, -1.0f, -0.6f), 200.0f, Vec3(0.6f, 0.8f, 1.0f), 35.0f, 4.0f}});
  s.lights.push_back(Light{DirectionalLight{Vec3(0.4f, -1.0f, -0.3f), Vec3(1.0f), 0.4f}});
  GlLight gl;
  gl.position = Vec4(-0.5f, 1.5f, 2.0f, 1.0f);
  gl.diffuse = Vec3(2.0f);
  gl.attenuation = Vec3(1.0f, 0.5f, 0.0f);
  s.lights.push_back(Light{gl});

  s.settings.max_depth = 1;
  s.settings.samples_per_pixel = 256;
  const Image traced = render_path(s, s.settings).image;

  RenderSettings fine = s.settings;
  fine.width *= 4;
  fine.height *= 4;
  const Image cast_fine = render_ray(s, fine);
  Image cast(s.settings.width, s.settings.height);
  for (int y = 0; y < cast.height; ++y)
    for (int x = 0; x < cast.width; ++x) {
      Vec3 sum(0.0f);
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) sum += cast_fine.at(4 * x + i, 4 * y + j);
      cast.at(x, y) = sum / 16.0f;
    }
  const auto dir = test::output_dir();
  save(traced, dir, "path_direct");
  save(cast, dir, "ray_lambert");

  double relative = 0.0, absolute = 0.0;
  int counted = 0;
  for (std::size_t i = 0; i < cast.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double ref = cast.pixels[i][c], got = traced.pixels[i][c];
      absolute += std::abs(got - ref);
      if (ref > 0.01) {
        relative += std::abs(got - ref) / ref;
        ++counted;
      }
    }
  relative /= counted;
  absolute /= 3.0 * static_cast<double>(cast.pixels.size());
  std::printf("[ direct   ] mean relative error %.4f%% over %d channel values, mean absolute error %.5f\n",
              100.0 * relative, counted, absolute);
  EXPECT_GT(counted, static_cast<int>(2 * cast.pixels.size()));
  EXPECT_LT(relative, 0.01);
  EXPECT_NEAR(mean(traced), mean(cast), 0.002 * mean(cast));
}

// With --path-brdf lecture the path tracer reflects the lights by the local model of settings.lighting:
// at max_depth 1, Phong shading and no ambient term, its pixel averages are the ray caster's picture with
// shadows (rendered 4×4 times larger and box-filtered, to average over the same pixel area as the jittered
// samples) within the Monte Carlo error of that area — for every lighting model, highlights included.
TEST(PathTracer, LectureBrdfAtDepthOneEqualsTheRayCasterForEveryLightingModel) {
  Scene s = small_scene(48, 36);
  s.camera.eye = Vec3(0.0f, 2.2f, 3.5f);
  s.camera.target = Vec3(0.0f, 0.3f, 0.0f);
  s.camera.fov_y = 50.0f;
  s.settings.shading = ShadingModel::phong;
  s.settings.shadows = true;
  s.settings.path_brdf = PathBrdf::lecture;
  s.settings.max_depth = 1;
  s.settings.samples_per_pixel = 256;
  add_object(s, make_plane(Vec2(20.0f), 4, 4), add_material(s, Vec3(0.6f, 0.5f, 0.4f), Vec3(0.3f), 12.0f));
  add_object(s, make_sphere(0.5f, 48, 24), add_material(s, Vec3(0.2f, 0.4f, 0.7f), Vec3(0.6f), 40.0f),
             translate(Vec3(0.3f, 0.5f, 0.0f)));
  add_point_light(s, Vec3(-1.5f, 3.0f, 1.0f), 300.0f, Vec3(1.0f, 0.9f, 0.8f));
  s.lights.push_back(Light{DirectionalLight{Vec3(0.4f, -1.0f, -0.3f), Vec3(1.0f), 0.4f}});
  GlLight gl;
  gl.position = Vec4(-0.5f, 1.5f, 2.0f, 1.0f);
  gl.diffuse = Vec3(0.8f);
  gl.specular = Vec3(0.5f, 0.6f, 0.7f);  // a specular colour of its own: the physical BRDF would not read it
  s.lights.push_back(Light{gl});

  for (LightingModel lighting : {LightingModel::lambert, LightingModel::phong, LightingModel::blinn_phong, LightingModel::gl}) {
    s.settings.lighting = lighting;
    const Image traced = render_path(s, s.settings).image;
    RenderSettings fine = s.settings;
    fine.width *= 4;
    fine.height *= 4;
    const Image cast_fine = render_ray(s, fine);
    double relative = 0.0, sum_traced = 0.0, sum_cast = 0.0;
    int counted = 0;
    for (int y = 0; y < traced.height; ++y)
      for (int x = 0; x < traced.width; ++x) {
        Vec3 cast(0.0f);
        for (int j = 0; j < 4; ++j)
          for (int i = 0; i < 4; ++i) cast += cast_fine.at(4 * x + i, 4 * y + j) / 16.0f;
        for (int c = 0; c < 3; ++c) {
          sum_traced += traced.at(x, y)[c];
          sum_cast += cast[c];
          if (cast[c] > 0.01f) {
            relative += std::abs(traced.at(x, y)[c] - cast[c]) / cast[c];
            ++counted;
          }
        }
      }
    relative /= counted;
    std::printf("[ lecture  ] %-12s mean relative error %.4f%% over %d channel values, ratio of sums %.5f\n",
                std::string(to_string(lighting)).c_str(), 100.0 * relative, counted, sum_traced / sum_cast);
    EXPECT_GT(counted, static_cast<int>(traced.pixels.size())) << to_string(lighting);
    EXPECT_LT(relative, 0.015) << to_string(lighting);
    EXPECT_NEAR(sum_traced / sum_cast, 1.0, 0.003) << to_string(lighting);
  }
}

// Next-event estimation from the smooth surface (ShadowOrigin): a coarse 12 × 6 sphere lit from the side,
// direct light only, is the ray caster's picture WITHOUT shadows — nothing shadows a convex smooth
// surface on its lit side, so no facet of the terminator band may drop out.
TEST(PathTracer, DirectLightOnACoarseSmoothSphereHasNoShadowedFacets) {
  Scene s = small_scene(48, 36);
  s.camera.eye = Vec3(0.0f, 0.6f, 4.0f);
  s.camera.fov_y = 40.0f;
  s.settings.lighting = LightingModel::lambert;
  s.settings.shading = ShadingModel::phong;
  s.settings.max_depth = 1;
  s.settings.samples_per_pixel = 64;
  add_object(s, make_sphere(1.0f, 12, 6), add_material(s, Vec3(0.8f)), rotate(10.0f, Vec3(0, 0, 1)));
  s.lights.push_back(Light{DirectionalLight{Vec3(-1.0f, -0.1f, -0.25f), Vec3(1.0f), 2.0f}});
  const Image traced = render_path(s, s.settings).image;
  RenderSettings fine = s.settings;
  fine.width *= 4;
  fine.height *= 4;
  fine.shadows = false;
  const Image cast_fine = render_ray(s, fine);
  double sum_traced = 0.0, sum_cast = 0.0;
  int darker = 0;
  for (int y = 0; y < traced.height; ++y)
    for (int x = 0; x < traced.width; ++x) {
      Vec3 cast(0.0f);
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) cast += cast_fine.at(4 * x + i, 4 * y + j) / 16.0f;
      sum_traced += traced.at(x, y).g;
      sum_cast += cast.g;
      // A pixel that lost most of its light (a silhouette pixel's coverage alone may halve it).
      darker += traced.at(x, y).g < 0.25f * cast.g - 0.005f;
    }
  std::printf("[ direct   ] coarse sphere: ratio of sums %.5f, pixels that lost their light %d\n", sum_traced / sum_cast,
              darker);
  EXPECT_NEAR(sum_traced / sum_cast, 1.0, 0.003);
  EXPECT_EQ(darker, 0);
}

// An emissive sphere (radiance Le, radius R) at height h over a diffuse floor (albedo ρ), nothing else.
// A sphere above the horizon gives the irradiance of a point source of intensity πR²·Le, so at
// distance d and angle θ: E = π·Le·(R/d)²·cosθ and L = (ρ/π)·E = ρ·Le·R²·h/d³. Direct lighting
// (max_depth 1) gathers it by emitter sampling and BRDF sampling weighed by MIS; counting either
// strategy twice or not at all would be off by a factor, not by a percent.
TEST(PathTracer, EmissiveSphereLightsTheFloorAsAPointSourceWould) {
  Scene s = small_scene(40, 30);
  s.camera.eye = Vec3(0.0f, 1.2f, 2.0f);
  s.camera.target = Vec3(0.0f, 0.0f, 0.0f);
  s.camera.fov_y = 50.0f;
  s.settings.max_depth = 1;
  s.settings.samples_per_pixel = 128;
  const float rho = 0.6f, le = 5.0f, radius = 0.12f, height = 0.5f;
  add_object(s, make_plane(Vec2(10.0f)), add_material(s, Vec3(rho)));
  add_object(s, make_sphere(radius, 64, 32), add_material(s, Vec3(0.0f), Vec3(0.0f), 1.0f, Vec3(le)),
             translate(Vec3(0.0f, height, 0.0f)));
  const Image image = render_path(s, s.settings).image;
  save(image, test::output_dir(), "emissive_sphere");

  double relative = 0.0, sum_got = 0.0, sum_expected = 0.0;
  int counted = 0;
  const DVec3 centre(0.0, height, 0.0);
  for (int y = 0; y < s.settings.height; ++y)
    for (int x = 0; x < s.settings.width; ++x) {
      // The expected pixel value: the analytic radiance averaged over the pixel (8×8 points), as the
      // path tracer's jittered samples average it. Pixels that see the sphere, or more than the
      // floor, are left out.
      double expected = 0.0;
      bool floor_only = true;
      for (int j = 0; j < 8 && floor_only; ++j)
        for (int i = 0; i < 8 && floor_only; ++i) {
          const Ray r = camera_ray(s.camera, s.settings.width, s.settings.height, x + (i + 0.5f) / 8.0f, y + (j + 0.5f) / 8.0f);
          const DVec3 o(r.origin), d(r.direction);
          const DVec3 oc = centre - o;
          const DVec3 q = o + (-o.y / d.y) * d;
          floor_only = d.y < 0.0 && glm::length(oc - glm::dot(oc, d) * d) > 1.5 * radius && std::abs(q.x) < 5.0 &&
                       std::abs(q.z) < 5.0;
          const double dist = glm::length(centre - q);
          expected += rho * le * radius * radius * height / (dist * dist * dist) / 64.0;
        }
      if (!floor_only) continue;
      relative += std::abs(image.at(x, y).g - expected) / expected;
      sum_got += image.at(x, y).g;
      sum_expected += expected;
      ++counted;
    }
  relative /= counted;
  std::printf("[ emitter  ] mean relative error %.3f%% over %d floor pixels, ratio of sums %.4f\n", 100.0 * relative,
              counted, sum_got / sum_expected);
  // At 128 spp a pixel is noisy (about 10%, falling as 1/√spp: 21%, 10%, 5% at 32, 128, 512 spp);
  // the floor's total (seeds 1..7: 0.989 to 1.017) holds the estimator's mean to the formula.
  EXPECT_GT(counted, 900);
  EXPECT_LT(relative, 0.15);
  EXPECT_NEAR(sum_got / sum_expected, 1.0, 0.03);
}

TEST(PathTracer, SameImageForAnyThreadCount) {
  Scene s = make_builtin_scene("cornell");
  s.settings.width = 24;
  s.settings.height = 24;
  s.settings.samples_per_pixel = 4;
  s.settings.threads = 1;
  const Image one = render_path(s, s.settings).image;
  for (int threads : {2, 3}) {
    s.settings.threads = threads;
    EXPECT_TRUE(identical(one, render_path(s, s.settings).image)) << threads << " threads";
  }
  s.settings.seed = 2;
  EXPECT_FALSE(identical(one, render_path(s, s.settings).image)) << "a different seed gives different noise";
}

// The callback sees the running average after every few samples; stopping it leaves the image of the
// samples done so far — the very image a render of that many samples gives.
TEST(PathTracer, ProgressiveCallbackCanStopTheRender) {
  Scene s = make_builtin_scene("cornell");
  s.settings.width = 20;
  s.settings.height = 20;
  s.settings.samples_per_pixel = 64;
  std::vector<int> seen;
  const PathResult stopped = render_path(
      s, s.settings,
      [&](const Image& average, int samples) {
        EXPECT_EQ(average.width, 20);
        seen.push_back(samples);
        return samples < 12;
      },
      PathProgressOptions{4, 0.0});
  ASSERT_EQ(seen, (std::vector<int>{4, 8, 12}));
  EXPECT_TRUE(stopped.stats.stopped);
  EXPECT_EQ(stopped.stats.samples_per_pixel, 12);
  s.settings.samples_per_pixel = 12;
  EXPECT_TRUE(identical(stopped.image, render_path(s, s.settings).image));
}

// The Cornell box at 64 samples per pixel, written out to be looked at; the light panel is the
// brightest thing in it, and every wall receives light.
TEST(PathTracer, CornellBox) {
  Scene s = make_builtin_scene("cornell");
  s.settings.width = 64;
  s.settings.height = 64;
  s.settings.samples_per_pixel = 64;
  const PathResult r = render_path(s, s.settings);
  save(r.image, test::output_dir(), "cornell_64spp");
  std::printf("[ cornell  ] 64x64 at 64 spp: %.2f s, %.0f samples/s, %llu rays\n", r.stats.seconds,
              r.stats.samples_per_second, static_cast<unsigned long long>(r.stats.rays));
  for (const Vec3& p : r.image.pixels) ASSERT_TRUE(is_finite(p));
  EXPECT_GT(mean(r.image), 0.05);
  // Colour bleeding: the left (red) wall's pixels are red, the right's green.
  const Vec3 left = r.image.at(4, 32), right = r.image.at(59, 32);
  EXPECT_GT(left.r, 2.0f * left.g);
  EXPECT_GT(right.g, 2.0f * right.r);
}

}  // namespace
