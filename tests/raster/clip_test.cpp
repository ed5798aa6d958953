// Near-plane clipping: triangles with vertices behind the camera show exactly their part in front of the
// near plane (checked pixel by pixel against a ray–plane intersection), never a wrapped-around image, and
// the varyings at clipped vertices are interpolated correctly.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "raster_testing.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/scene/camera.hpp"

namespace {

using namespace raster_testing;

// Passes the world position to the fragment, which writes it as the colour.
struct WorldPositionShader {
  static constexpr int varying_count = 3;
  Mat4 view_projection{1.0f};
  Vec4 vertex(const VertexInput& in, Varyings<3>& out) const {
    out.set(0, in.position);
    return view_projection * Vec4(in.position, 1.0f);
  }
  Vec3 fragment(const Varyings<3>& in, const FragmentContext&) const { return in.vec3(0); }
};

constexpr int kWidth = 48, kHeight = 36;
const Vec3 kUnset(-100.0f);

Camera test_camera(float near = 0.5f) {
  Camera camera;
  camera.eye = Vec3(0.0f);
  camera.target = Vec3(0.0f, 0.0f, -1.0f);
  camera.up = Vec3(0.0f, 1.0f, 0.0f);
  camera.fov_y = 70.0f;
  camera.near = near;
  camera.far = 50.0f;
  return camera;
}

struct PixelCheck {
  int covered = 0, expected_covered = 0, ambiguous = 0;
};

// Renders the triangle and compares every pixel with the ray through its centre: covered exactly when the
// ray meets the triangle in front of the near plane (pixels within a hair of an edge are skipped), and
// then the colour is the hit point.
PixelCheck check_against_rays(const std::array<Vec3, 3>& p, float near = 0.5f) {
  const Camera camera = test_camera(near);
  TriangleSoup soup;
  soup.add(p[0], p[1], p[2]);
  RenderTarget target(kWidth, kHeight, kUnset);
  const float aspect = static_cast<float>(kWidth) / kHeight;
  draw(WorldPositionShader{camera.projection(aspect) * camera.view()}, soup.view(), target);

  const glm::dvec3 a(p[0]), b(p[1]), c(p[2]);
  const glm::dvec3 n = glm::cross(b - a, c - a);
  // A plane passing close to the eye is seen edge-on, where no float pipeline is accurate: keep away.
  EXPECT_GT(std::abs(glm::dot(a, n)) / glm::length(n), 0.3) << "the eye is too close to the triangle's plane";
  PixelCheck check;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Ray ray = camera_ray(camera, kWidth, kHeight, x + 0.5f, y + 0.5f);
      const glm::dvec3 o(ray.origin), d(ray.direction);
      const double t = glm::dot(a - o, n) / glm::dot(d, n);
      const glm::dvec3 hit = o + t * d;
      // Barycentric coordinates of the hit (signed areas relative to the whole triangle).
      const double area = glm::dot(n, n);
      const double l0 = glm::dot(glm::cross(c - b, hit - b), n) / area;
      const double l1 = glm::dot(glm::cross(a - c, hit - c), n) / area;
      const double l2 = 1.0 - l0 - l1;
      const double depth = -hit.z;  // the camera looks down −z from the origin
      const double margin = std::min({l0, l1, l2, (depth - camera.near) / camera.near});
      const bool covered = target.colour.at(x, y) != kUnset;
      if (std::abs(margin) < 2e-3 || !std::isfinite(t)) {
        ++check.ambiguous;
        continue;
      }
      const bool expected = t > 0.0 && margin > 0.0;
      check.covered += covered;
      check.expected_covered += expected;
      EXPECT_EQ(covered, expected) << "pixel (" << x << ", " << y << ")";
      if (covered && expected) {
        const Vec3 got = target.colour.at(x, y);
        const double tolerance = 1e-3 * std::max(1.0, glm::length(hit));
        EXPECT_NEAR(got.x, hit.x, tolerance) << "pixel (" << x << ", " << y << ")";
        EXPECT_NEAR(got.y, hit.y, tolerance) << "pixel (" << x << ", " << y << ")";
        EXPECT_NEAR(got.z, hit.z, tolerance) << "pixel (" << x << ", " << y << ")";
      }
    }
  return check;
}

TEST(NearClipping, OneVertexBehindTheCamera) {
  const PixelCheck check = check_against_rays({Vec3(-3, -1.5f, -4), Vec3(3, -1, -5), Vec3(0.5f, 0.2f, 3)});
  EXPECT_GT(check.expected_covered, 200);
  EXPECT_LT(check.ambiguous, 200);
}

TEST(NearClipping, TwoVerticesBehindTheCamera) {
  // Seen only as a sliver near the bottom of the picture; a wrapped-around projection of the two vertices
  // behind the eye would paint the top.
  const PixelCheck check = check_against_rays({Vec3(-2, -1, 4), Vec3(2, -1.2f, 4), Vec3(0.3f, 0.4f, -6)});
  EXPECT_GT(check.expected_covered, 100);
  EXPECT_LT(check.ambiguous, 200);
}

TEST(NearClipping, VertexInTheEyePlaneAndAFloorRunningBehindTheViewer) {
  check_against_rays({Vec3(-1, 0.6f, 0), Vec3(1, -1, -5), Vec3(2, 1, -3)});  // one vertex at w = 0
  // A floor under the camera reaching far behind it: the near plane cuts it into a quadrilateral.
  const PixelCheck check = check_against_rays({Vec3(-10, -1, 10), Vec3(10, -1, 10), Vec3(0, -1, -30)});
  EXPECT_GT(check.expected_covered, kWidth * kHeight / 4);
}

TEST(NearClipping, PartBetweenTheEyeAndTheNearPlaneIsCutAway) {
  // In view but nearer than the near plane (2): the near plane, not just w > 0, bounds what is drawn.
  const PixelCheck check = check_against_rays({Vec3(-0.6f, -0.4f, -1), Vec3(0.6f, -0.4f, -1), Vec3(0, 0.6f, -5)}, 2.0f);
  EXPECT_GT(check.expected_covered, 20);
  // And with a vertex behind the eye as well.
  check_against_rays({Vec3(-0.6f, -0.4f, 1), Vec3(0.6f, -0.5f, -1.5f), Vec3(0.1f, 0.6f, -5)}, 2.0f);
}

TEST(NearClipping, TriangleEntirelyBehindTheCameraDrawsNothing) {
  const PixelCheck check = check_against_rays({Vec3(-3, -1, 4), Vec3(3, -1, 4), Vec3(0, 2, 6)});
  EXPECT_EQ(check.covered, 0);
}

}  // namespace
