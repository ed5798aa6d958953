// Interpolation: varyings perspective-correct (against the analytic uv of the ray–plane intersection at
// each pixel centre), depth linear in screen space with GL_LESS, independent of the drawing order.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "raster_testing.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/scene/camera.hpp"

namespace {

using namespace raster_testing;

// A checkerboard textured by uv: colour = (u, v, checker).
struct CheckerShader {
  static constexpr int varying_count = 2;
  Mat4 view_projection{1.0f};
  Vec4 vertex(const VertexInput& in, Varyings<2>& out) const {
    out.set(0, in.uv);
    return view_projection * Vec4(in.position, 1.0f);
  }
  Vec3 fragment(const Varyings<2>& in, const FragmentContext&) const {
    const Vec2 uv = in.vec2(0);
    const int cell = static_cast<int>(std::floor(8.0f * uv.x)) + static_cast<int>(std::floor(8.0f * uv.y));
    return Vec3(uv, static_cast<float>(cell & 1));
  }
};

TEST(Interpolation, PerspectiveCorrectUvOnATiltedCheckerboard) {
  constexpr int w = 64, h = 48;
  Camera camera;
  camera.eye = Vec3(0.0f, 1.0f, 0.0f);
  camera.target = Vec3(0.0f, 0.0f, -4.0f);
  camera.fov_y = 60.0f;
  // A floor quad (y = 0) from z = −1 to z = −21 with u along x and v along −z.
  const std::array<Vec3, 4> corner{Vec3(-3, 0, -1), Vec3(3, 0, -1), Vec3(3, 0, -21), Vec3(-3, 0, -21)};
  const std::array<Vec2, 4> uv{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  TriangleSoup soup;
  soup.positions.assign(corner.begin(), corner.end());
  soup.uvs.assign(uv.begin(), uv.end());
  soup.indices = {0, 1, 2, 0, 2, 3};
  const Mat4 vp = camera.projection(static_cast<float>(w) / h) * camera.view();
  const Vec3 unset(-1.0f);
  RenderTarget target(w, h, unset);
  draw(CheckerShader{vp}, soup.view(), target);

  // The screen-space (affine) interpolation a rasterizer without the 1/w correction would give.
  std::array<glm::dvec2, 4> screen;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3 ndc = transform_point(vp, corner[i]);
    screen[i] = glm::dvec2((ndc.x + 1.0) * 0.5 * w, (1.0 - ndc.y) * 0.5 * h);
  }
  auto affine_uv = [&](glm::dvec2 p, bool* inside) {
    for (const std::array<std::size_t, 3>& t : {std::array<std::size_t, 3>{0, 1, 2}, std::array<std::size_t, 3>{0, 2, 3}}) {
      const glm::dvec2 a = screen[t[0]], b = screen[t[1]], c = screen[t[2]];
      auto cross = [](glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; };
      const double area = cross(b - a, c - a);
      const double l1 = cross(p - a, c - a) / area, l2 = cross(b - a, p - a) / area, l0 = 1 - l1 - l2;
      if (l0 >= 0 && l1 >= 0 && l2 >= 0) {
        *inside = true;
        return glm::dvec2(uv[t[0]]) * l0 + glm::dvec2(uv[t[1]]) * l1 + glm::dvec2(uv[t[2]]) * l2;
      }
    }
    *inside = false;
    return glm::dvec2(0.0);
  };

  int covered = 0, checker_agrees = 0;
  double worst = 0.0, worst_affine = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Vec3 got = target.colour.at(x, y);
      if (got == unset) continue;
      ++covered;
      // Analytic uv: the ray through the pixel centre meets the floor y = 0.
      const Ray ray = camera_ray(camera, w, h, x + 0.5f, y + 0.5f);
      const double t = -static_cast<double>(ray.origin.y) / ray.direction.y;
      const glm::dvec3 hit = glm::dvec3(ray.origin) + t * glm::dvec3(ray.direction);
      const glm::dvec2 expected((hit.x + 3.0) / 6.0, (-1.0 - hit.z) / 20.0);
      worst = std::max({worst, std::abs(got.x - expected.x), std::abs(got.y - expected.y)});
      bool inside = false;
      const glm::dvec2 affine = affine_uv(glm::dvec2(x + 0.5, y + 0.5), &inside);
      if (inside) worst_affine = std::max({worst_affine, std::abs(affine.x - expected.x), std::abs(affine.y - expected.y)});
      const int cell = static_cast<int>(std::floor(8 * expected.x)) + static_cast<int>(std::floor(8 * expected.y));
      checker_agrees += got.z == static_cast<float>(cell & 1);
    }
  EXPECT_GT(covered, w * h / 4);
  EXPECT_LT(worst, 1e-3) << "perspective-correct uv";
  EXPECT_GT(worst_affine, 0.05) << "the case must be one where screen-linear interpolation is visibly wrong";
  EXPECT_GT(checker_agrees, covered * 95 / 100);  // all but pixels a hair from a cell boundary
}

// Each vertex carries its colour.
struct ColourShader {
  static constexpr int varying_count = 3;
  Vec3 colour;
  Vec4 vertex(const VertexInput& in, Varyings<3>& out) const {
    out.set(0, colour);
    return Vec4(in.position, 1.0f);
  }
  Vec3 fragment(const Varyings<3>& in, const FragmentContext&) const { return in.vec3(0); }
};

TEST(Interpolation, NearestSurfaceWinsWhateverTheDrawingOrder) {
  constexpr int size = 32;
  const Vec3 red(1, 0, 0), blue(0, 0, 1);
  TriangleSoup far_tri, near_tri;
  // Far: z_ndc 0.4; near: z_ndc from −0.6 to 0.9 across x, so it pierces the far one.
  far_tri.add(Vec3(-0.9f, -0.9f, 0.4f), Vec3(0.9f, -0.9f, 0.4f), Vec3(0.0f, 0.9f, 0.4f));
  near_tri.add(Vec3(-0.9f, 0.8f, -0.6f), Vec3(0.9f, 0.7f, 0.9f), Vec3(0.1f, -0.8f, 0.5f));

  auto render = [&](bool far_first) {
    RenderTarget target(size, size);
    if (far_first) {
      draw(ColourShader{red}, far_tri.view(), target);
      draw(ColourShader{blue}, near_tri.view(), target);
    } else {
      draw(ColourShader{blue}, near_tri.view(), target);
      draw(ColourShader{red}, far_tri.view(), target);
    }
    return target;
  };
  const RenderTarget a = render(true), b = render(false);
  EXPECT_EQ(a.colour.pixels, b.colour.pixels);
  EXPECT_EQ(a.depth, b.depth);
  // Per pixel centre, the analytic answer: which triangles contain it, and the depth of each plane there.
  struct Analytic {
    bool inside = false;
    double margin = 0.0;  // distance in barycentric terms from the nearest edge
    double z = 0.0;       // z_ndc of the plane at the centre
  };
  auto analytic = [](const TriangleSoup& soup, double x, double y) {
    const glm::dvec3 a(soup.positions[0]), b(soup.positions[1]), c(soup.positions[2]);
    auto cross = [](glm::dvec3 u, glm::dvec3 v, double px, double py) {
      return (v.x - u.x) * (py - u.y) - (v.y - u.y) * (px - u.x);
    };
    const double area = cross(a, b, c.x, c.y);
    const double l0 = cross(b, c, x, y) / area, l1 = cross(c, a, x, y) / area, l2 = cross(a, b, x, y) / area;
    Analytic r;
    r.margin = std::min({l0, l1, l2});
    r.inside = r.margin > 0.0;
    r.z = l0 * a.z + l1 * b.z + l2 * c.z;
    return r;
  };
  int near_wins = 0, far_wins = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double nx = 2.0 * (x + 0.5) / size - 1.0, ny = 1.0 - 2.0 * (y + 0.5) / size;
      const Analytic f = analytic(far_tri, nx, ny), n = analytic(near_tri, nx, ny);
      if (std::abs(f.margin) < 1e-3 || std::abs(n.margin) < 1e-3 || std::abs(f.z - n.z) < 1e-3) continue;
      const Vec3 got = a.colour.at(x, y);
      const std::size_t i = static_cast<std::size_t>(y * size + x);
      if (f.inside && n.inside) {
        const bool near_in_front = n.z < f.z;
        near_wins += near_in_front;
        far_wins += !near_in_front;
        EXPECT_EQ(got, near_in_front ? blue : red) << "pixel (" << x << ", " << y << ")";
        // Depth is z_win = (z_ndc + 1)/2, of the nearer plane (moved a little by snapping the vertices
        // to 1/256 pixel: the near plane's depth changes by 0.03 per pixel).
        EXPECT_NEAR(a.depth[i], (std::min(n.z, f.z) + 1.0) / 2.0, 1e-4) << "pixel (" << x << ", " << y << ")";
      } else if (f.inside || n.inside) {
        EXPECT_EQ(got, f.inside ? red : blue) << "pixel (" << x << ", " << y << ")";
      } else {
        EXPECT_EQ(got, Vec3(0.0f)) << "pixel (" << x << ", " << y << ")";
        EXPECT_EQ(a.depth[i], 1.0f);
      }
    }
  EXPECT_GT(near_wins, 20);
  EXPECT_GT(far_wins, 20);
}

}  // namespace
