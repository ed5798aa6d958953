// tests/render/supersample_test.cpp — `samples` anti-aliasing and `transparent` coverage, through
// render() on both one-sample back ends (and the path tracer's coverage).
//
// The scene: an orthographic camera one world unit per pixel (a 16 × 8 picture, world x = pixel x − 8,
// world y = 4 − pixel y), a black background, and a self-lit white surface (emission 1, no lights,
// no ambient), so a pixel's colour is exactly the fraction of its samples that hit the surface.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shadelab/core/error.hpp"
#include "shadelab/render/render.hpp"

namespace shadelab {
namespace {

constexpr int kWidth = 16, kHeight = 8;

// The surface is the half-plane a·x + b·y ≥ c (world units), cut as a large triangle.
struct HalfPlane {
  double a, b, c;
  bool inside(double x, double y) const { return a * x + b * y >= c; }
};

Scene half_plane_scene(const HalfPlane& h, Backend backend, int samples, bool transparent) {
  Scene s;
  s.name = "half plane";
  s.camera.projection_type = Projection::orthographic;
  s.camera.eye = Vec3(0, 0, 5);
  s.camera.target = Vec3(0, 0, 0);
  s.camera.height = static_cast<float>(kHeight);
  s.settings.width = kWidth;
  s.settings.height = kHeight;
  s.settings.backend = backend;
  s.settings.lighting = LightingModel::lambert;
  s.settings.ambient = Vec3(0.0f);
  s.settings.background = Vec3(0.0f);
  s.settings.samples = samples;
  s.settings.transparent = transparent;
  s.settings.samples_per_pixel = 256;
  Material white;
  white.front.ambient = white.front.diffuse = Vec3(0.0f);
  white.front.emission = Vec3(1.0f);
  white.back = white.front;
  s.materials.push_back(white);
  // A triangle far larger than the picture whose one edge in view is the half-plane's boundary:
  // the boundary's foot point p0, its direction t, and the inward normal n.
  const double len = std::hypot(h.a, h.b);
  const DVec3 n(h.a / len, h.b / len, 0.0), t(-n.y, n.x, 0.0), p0 = n * (h.c / len);
  const double far = 1000.0;
  Mesh m;
  m.positions = {Vec3(p0 - far * t), Vec3(p0 + far * t), Vec3(p0 + far * n)};
  m.normals.assign(3, Vec3(0, 0, 1));
  if (glm::cross(DVec3(m.positions[1] - m.positions[0]), DVec3(m.positions[2] - m.positions[0])).z > 0)
    m.indices = {0, 1, 2};
  else
    m.indices = {0, 2, 1};
  s.meshes.push_back(m);
  s.objects.push_back(Object{0, 0, Mat4(1.0f)});
  return s;
}

// The exact fraction of pixel (px, py) inside the half-plane: the pixel's square clipped by the
// plane (Sutherland–Hodgman, one edge), then the shoelace area.
double analytic_coverage(const HalfPlane& h, int px, int py) {
  const double x0 = px - 8.0, y1 = 4.0 - py;
  std::vector<DVec3> square{{x0, y1 - 1, 0}, {x0 + 1, y1 - 1, 0}, {x0 + 1, y1, 0}, {x0, y1, 0}}, clipped;
  auto f = [&](const DVec3& p) { return h.a * p.x + h.b * p.y - h.c; };
  for (std::size_t i = 0; i < square.size(); ++i) {
    const DVec3 p = square[i], q = square[(i + 1) % square.size()];
    if (f(p) >= 0) clipped.push_back(p);
    if ((f(p) >= 0) != (f(q) >= 0)) clipped.push_back(p + (q - p) * (f(p) / (f(p) - f(q))));
  }
  double area = 0.0;
  for (std::size_t i = 0; i < clipped.size(); ++i) {
    const DVec3 p = clipped[i], q = clipped[(i + 1) % clipped.size()];
    area += p.x * q.y - q.x * p.y;
  }
  return std::abs(area) / 2.0;
}

TEST(Supersample, AxisAlignedEdgeGivesTheAreaFraction) {
  // With s × s samples, an edge at a multiple of 1/s inside a pixel leaves exactly that fraction of
  // the samples on each side, so the colour is the analytic coverage (to within 1/(2N)).
  for (const Backend backend : {Backend::raster, Backend::ray})
    for (const int samples : {4, 16}) {
      const int s = static_cast<int>(std::lround(std::sqrt(samples)));
      for (int k = 1; k < s; ++k) {
        const double edge = -2.0 + static_cast<double>(k) / s;  // inside pixel column 6
        const HalfPlane h{1, 0, edge};
        const Scene scene = half_plane_scene(h, backend, samples, false);
        const Image image = render(scene, scene.settings);
        SCOPED_TRACE(std::string(to_string(backend)) + ", samples " + std::to_string(samples) + ", k " + std::to_string(k));
        for (int y = 0; y < kHeight; ++y) {
          EXPECT_NEAR(image.at(6, y).r, 1.0 - static_cast<double>(k) / s, 1.0 / (2 * samples));
          EXPECT_FLOAT_EQ(image.at(5, y).r, 0.0f);  // outside
          EXPECT_FLOAT_EQ(image.at(7, y).r, 1.0f);  // a flat-coloured interior is unchanged
          EXPECT_FLOAT_EQ(image.at(15, y).g, 1.0f);
        }
      }
    }
}

TEST(Supersample, DiagonalEdgeFollowsTheAreaFraction) {
  // A straight edge at any angle: each column of s samples is off its column's exact area by at
  // most 1/(2s), so a pixel by at most 1/(2s); over the edge pixels the errors mostly cancel.
  const HalfPlane h{-0.3, 1.0, 0.1234};  // y ≥ 0.3x + 0.1234
  for (const Backend backend : {Backend::raster, Backend::ray})
    for (const int samples : {4, 16}) {
      const Scene scene = half_plane_scene(h, backend, samples, false);
      const Image image = render(scene, scene.settings);
      const double s = std::sqrt(samples);
      double total_error = 0.0;
      int edge_pixels = 0;
      SCOPED_TRACE(std::string(to_string(backend)) + ", samples " + std::to_string(samples));
      for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
          const double exact = analytic_coverage(h, x, y);
          EXPECT_NEAR(image.at(x, y).r, exact, 1.0 / (2 * s) + 1e-6) << x << ", " << y;
          if (exact > 0.0 && exact < 1.0) {
            total_error += std::abs(image.at(x, y).r - exact);
            ++edge_pixels;
          }
        }
      ASSERT_GT(edge_pixels, 10);
      EXPECT_LT(total_error / edge_pixels, 1.0 / samples + 1e-6);
      // Without anti-aliasing every pixel is all or nothing.
      Scene one = scene;
      one.settings.samples = 1;
      const Image hard = render(one, one.settings);
      for (const Vec3& p : hard.pixels) EXPECT_TRUE(p.r == 0.0f || p.r == 1.0f);
    }
}

TEST(Supersample, TransparentCoverageIsUnpremultiplied) {
  // A white surface on a black background: with coverage, an edge pixel stays white and its alpha
  // is the fraction covered; the background is alpha 0, the interior alpha 1.
  const HalfPlane h{1, 0, -2.0 + 0.25};
  for (const Backend backend : {Backend::raster, Backend::ray}) {
    SCOPED_TRACE(std::string(to_string(backend)));
    const Scene scene = half_plane_scene(h, backend, 16, true);
    const Image image = render(scene, scene.settings);
    ASSERT_TRUE(image.has_alpha());
    ASSERT_EQ(image.alpha.size(), image.pixels.size());
    for (int y = 0; y < kHeight; ++y) {
      EXPECT_FLOAT_EQ(image.alpha[image.index(5, y)], 0.0f);
      EXPECT_FLOAT_EQ(image.alpha[image.index(6, y)], 0.75f);
      EXPECT_NEAR(image.at(6, y).r, 1.0f, 1e-6f);  // white, not 0.75 grey
      EXPECT_FLOAT_EQ(image.alpha[image.index(7, y)], 1.0f);
      EXPECT_FLOAT_EQ(image.at(7, y).r, 1.0f);
    }
    // One sample per pixel: alpha is 0 or 1, from the depth buffer or the camera ray.
    Scene one = scene;
    one.settings.samples = 1;
    const Image hard = render(one, one.settings);
    ASSERT_TRUE(hard.has_alpha());
    for (int y = 0; y < kHeight; ++y) {
      EXPECT_EQ(hard.alpha[hard.index(5, y)], 0.0f);
      EXPECT_EQ(hard.alpha[hard.index(7, y)], 1.0f);
    }
    // Opaque unless asked.
    const Scene opaque = half_plane_scene(h, backend, 16, false);
    EXPECT_FALSE(render(opaque, opaque.settings).has_alpha());
  }
}

TEST(Supersample, PathTracerCoverageFromItsJitteredSamples) {
  // The path tracer ignores `samples` (its spp are jittered in the pixel already); with transparent,
  // alpha is the fraction of camera rays that hit, and the colour is the hits' own.
  const HalfPlane h{1, 0, -2.0 + 0.25};
  Scene scene = half_plane_scene(h, Backend::path, 16, true);
  scene.settings.threads = 2;
  const Image image = render(scene, scene.settings);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_TRUE(image.has_alpha());
  for (int y = 0; y < kHeight; ++y) {
    EXPECT_EQ(image.alpha[image.index(5, y)], 0.0f);
    EXPECT_EQ(image.alpha[image.index(7, y)], 1.0f);
    // 256 jittered samples: the binomial standard deviation of a 0.75 fraction is 0.027.
    EXPECT_NEAR(image.alpha[image.index(6, y)], 0.75f, 0.12f);
    EXPECT_NEAR(image.at(6, y).r, 1.0f, 1e-5f);
  }
}

TEST(Supersample, RefusesWhatItCannotDo) {
  Scene scene = half_plane_scene(HalfPlane{1, 0, 0}, Backend::raster, 3, false);
  EXPECT_THROW(render(scene, scene.settings), InputError);  // not a perfect square
  scene.settings.samples = 256;
  scene.settings.width = 2048;
  scene.settings.height = 2048;
  EXPECT_THROW(render(scene, scene.settings), InputError);  // 32768 on a side: over the budget
  scene.settings.backend = Backend::path;                  // which the path tracer does not need
  EXPECT_NO_THROW(validate_settings(scene.settings));
}

}  // namespace
}  // namespace shadelab
