// tests/ray/radiosity_test.cpp — progressive radiosity: form factors against closed forms, energy, and the
// Cornell box against the path tracer.
//
// Owns: tests of include/shadelab/ray/radiosity.hpp. Must not touch: library code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ray_test_helpers.hpp"
#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/ray/radiosity.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"

namespace {

using namespace shadelab;
using namespace shadelab::ray_test;

// Σ (B − E)·A over the patches, summed over the channels: the power the surfaces reflect.
double reflected_power(const RadiositySolution& s) {
  double sum = 0.0;
  for (std::size_t j = 0; j < s.patch_area.size(); ++j) {
    const Vec3 r = s.patch_radiosity[j] - s.patch_emission[j];
    sum += (r.r + r.g + r.b) * s.patch_area[j];
  }
  return sum;
}

double emitted_power(const RadiositySolution& s) {
  double sum = 0.0;
  for (std::size_t j = 0; j < s.patch_area.size(); ++j) {
    const Vec3 e = s.patch_emission[j];
    sum += (e.r + e.g + e.b) * s.patch_area[j];
  }
  return sum;
}

// Hottel's closed form for two directly opposed parallel rectangles a × b at distance c
// (Howell's catalogue, C-11): X = a/c, Y = b/c,
//   F = 2/(πXY)·[ln √((1+X²)(1+Y²)/(1+X²+Y²)) + X√(1+Y²)·atan(X/√(1+Y²)) + Y√(1+X²)·atan(Y/√(1+X²)) − X·atan X − Y·atan Y]
double parallel_rectangles(double a, double b, double c) {
  const double x = a / c, y = b / c, pi = 3.14159265358979323846;
  const double sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
  return 2.0 / (pi * x * y) *
         (std::log(std::sqrt((1 + x * x) * (1 + y * y) / (1 + x * x + y * y))) + x * sy * std::atan(x / sy) +
          y * sx * std::atan(y / sx) - x * std::atan(x) - y * std::atan(y));
}

TEST(RadiosityFormFactor, DiscApproximationIsExactForADiscSeenAlongItsAxis) {
  // A disc of radius R seen face-on from height h: F = R²/(h² + R²).
  for (const float radius : {0.1f, 0.5f, 2.0f})
    for (const float height : {0.25f, 1.0f, 3.0f}) {
      const float expected = radius * radius / (height * height + radius * radius);
      EXPECT_NEAR(disc_form_factor(Vec3(0.0f), Vec3(0, 1, 0), kPi * radius * radius, Vec3(0, height, 0), Vec3(0, -1, 0)),
                  expected, 1e-6f);
    }
  // Facing away on either side: nothing.
  EXPECT_EQ(disc_form_factor(Vec3(0.0f), Vec3(0, 1, 0), 1.0f, Vec3(0, 1, 0), Vec3(0, 1, 0)), 0.0f);
  EXPECT_EQ(disc_form_factor(Vec3(0.0f), Vec3(0, -1, 0), 1.0f, Vec3(0, 1, 0), Vec3(0, -1, 0)), 0.0f);
}

// A unit square emitting upward at y = 0 (ρ = 0) and a square of ρ = 0.5 facing it at y = c: the receiver
// reflects ρ·F·Φ, F the form factor from the emitter to the receiver. Nothing comes back (ρ = 0 below,
// and the receiver's patches are coplanar), so the solution is one pass: only the form factors count.
TEST(Radiosity, TwoParallelSquaresExchangeHottelsFormFactor) {
  for (const float distance : {0.5f, 1.0f, 2.0f}) {
    Scene s = small_scene(16, 16);
    add_object(s, make_plane(Vec2(1.0f)), add_material(s, Vec3(0.0f), Vec3(0.0f), 1.0f, Vec3(1.0f)));
    add_object(s, make_plane(Vec2(1.0f)), add_material(s, Vec3(0.5f)),
               translate(Vec3(0, distance, 0)) * rotate(180.0f, Vec3(1, 0, 0)));
    s.settings.patch_size = 0.15f;
    s.settings.radiosity_threshold = 1e-4f;
    const RadiositySolution solution = solve_radiosity(s, s.settings);
    const double form_factor = reflected_power(solution) / (0.5 * emitted_power(solution));
    const double expected = parallel_rectangles(1.0, 1.0, distance);
    std::printf("[ parallel ] c = %.2f: F = %.4f, closed form %.4f (%zu patches)\n", distance, form_factor, expected,
                solution.patch_area.size());
    EXPECT_NEAR(form_factor, expected, 0.01 * expected);
  }
}

}  // namespace

namespace {

// A closed box of reflectance ρ seen from inside (mirrored, so its faces' windings point inward), every
// face emitting: all emitted power is absorbed in the end, so the surfaces reflect Φ·(ρ + ρ² + …) =
// Φ·ρ/(1 − ρ) once the solution has converged — the most any scene of reflectance ≤ ρ can reflect.
TEST(Radiosity, ClosedBoxReflectsEmittedTimesRhoOverOneMinusRho) {
  for (const float rho : {0.3f, 0.6f}) {
    Scene s = small_scene(16, 16);
    add_object(s, make_cube(2.0f), add_material(s, Vec3(rho), Vec3(0.0f), 1.0f, Vec3(0.5f)), scale(Vec3(-1, 1, 1)));
    s.settings.patch_size = 0.5f;
    s.settings.radiosity_threshold = 1e-3f;
    const RadiositySolution solution = solve_radiosity(s, s.settings);
    const double bound = emitted_power(solution) * rho / (1.0 - rho), reflected = reflected_power(solution);
    std::printf("[ closed   ] rho %.1f: reflected %.4f, emitted·ρ/(1−ρ) %.4f (ratio %.5f, %d shots, %zu patches)\n", rho,
                reflected, bound, reflected / bound, solution.report.shots, solution.patch_area.size());
    EXPECT_LE(reflected, bound * (1.0 + 1e-4));
    EXPECT_GE(reflected, bound * (1.0 - 0.03));
  }
}

// The open Cornell box loses light through its front: it reflects less than the bound of its brightest
// reflectance (0.73).
TEST(Radiosity, CornellBoxReflectsLessThanEmittedTimesRhoOverOneMinusRho) {
  Scene s = make_builtin_scene("cornell");
  s.settings.threads = 2;
  s.settings.patch_size = 0.36f;
  const RadiositySolution solution = solve_radiosity(s, s.settings);
  const double rho = 0.73, bound = emitted_power(solution) * rho / (1.0 - rho), reflected = reflected_power(solution);
  std::printf("[ cornell  ] reflected %.4f, emitted·ρ/(1−ρ) %.4f (%d shots, %zu patches, %.2f s)\n", reflected, bound,
              solution.report.shots, solution.patch_area.size(), solution.seconds);
  EXPECT_LT(reflected, bound);
  EXPECT_GT(reflected, 0.0);
}

}  // namespace

namespace {

// RMS difference of two images' linear values, each clamped to [0, 1] first (the light panel is far
// brighter than 1 in both and would weigh its edge pixels alone).
double rms_difference(const Image& a, const Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double d = std::clamp(a.pixels[i][c], 0.0f, 1.0f) - std::clamp(b.pixels[i][c], 0.0f, 1.0f);
      sum += d * d;
    }
  return std::sqrt(sum / (3.0 * static_cast<double>(a.pixels.size())));
}

Scene diffuse_cornell(int size) {
  Scene s = make_builtin_scene("cornell");
  for (Material& m : s.materials) m.front.specular = m.back.specular = Vec3(0.0f);  // diffuse only
  s.settings.width = s.settings.height = size;
  s.settings.threads = 2;
  s.settings.output = OutputEncoding::linear;
  return s;
}

TEST(Radiosity, CornellBoxAgreesWithThePathTracersDiffuseImage) {
  Scene s = diffuse_cornell(64);
  s.settings.samples_per_pixel = 128;
  s.settings.max_depth = 16;
  const Image path = render_path(s, s.settings).image;
  s.settings.seed = 7;
  const Image path_again = render_path(s, s.settings).image;
  RenderSettings radiosity = s.settings;
  radiosity.backend = Backend::radiosity;
  radiosity.patch_size = 0.36f;
  const Image solved = render(s, radiosity);
  RenderSettings local = s.settings;
  local.backend = Backend::raster;
  local.lighting = LightingModel::lambert;
  local.shading = ShadingModel::gouraud;
  local.ambient = Vec3(0.0f);
  const Image lambert = render(s, local);
  const double noise = rms_difference(path, path_again), error = rms_difference(solved, path),
               local_error = rms_difference(lambert, path);
  std::printf("[ cornell  ] RMS radiosity − path %.4f, path − path (noise) %.4f, direct-only lambert − path %.4f\n", error,
              noise, local_error);
  const auto dir = shadelab::test::output_dir();
  save(path, dir, "radiosity-cornell-path");
  save(solved, dir, "radiosity-cornell-radiosity");
  // Measured (64 × 64, 128 spp, patches of 0.36 m): radiosity − path 0.040, of which the path tracer's own
  // noise is about 0.022 (two seeds; one image against the mean is 1/√2 of that); the rest is the patches'
  // piecewise-linear light (the blocks' contact shadows and the corners are smeared over a patch). The
  // direct light alone (lambert, Gouraud, the proxy spot, no ambient) is 0.107 away: 0.06 passes the
  // solution and fails an answer without bounces.
  EXPECT_LT(noise, 0.03);
  EXPECT_LT(error, 0.06);
  EXPECT_GT(local_error, 0.06);
}

}  // namespace
