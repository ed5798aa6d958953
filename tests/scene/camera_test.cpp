// The pinhole camera: primary rays go exactly where the projection sends points.
#include <gtest/gtest.h>

#include "shadelab/core/transform.hpp"
#include "shadelab/scene/camera.hpp"

namespace {

using namespace shadelab;

TEST(Camera, CentreRayLooksAtTheTarget) {
  Camera c;
  c.eye = Vec3(1, 2, 3);
  c.target = Vec3(-1, 0, -2);
  const Ray r = camera_ray(c, 64, 48, 32.0f, 24.0f);
  const Vec3 expected = glm::normalize(c.target - c.eye);
  EXPECT_NEAR(glm::dot(r.direction, expected), 1.0f, 1e-6f);
  EXPECT_EQ(r.origin, c.eye);
}

TEST(Camera, RaysProjectBackToTheirPixel) {
  Camera c;
  c.eye = Vec3(0.5f, 1.5f, 4.0f);
  c.target = Vec3(0, 0.5f, 0);
  c.fov_y = 50.0f;
  const int w = 40, h = 30;
  const Mat4 clip = c.projection(static_cast<float>(w) / h) * c.view();
  for (float wx : {0.5f, 10.5f, 39.5f})
    for (float wy : {0.5f, 15.0f, 29.5f}) {
      const Ray r = camera_ray(c, w, h, wx, wy);
      const Vec3 ndc = transform_point(clip, r.at(3.0f));
      EXPECT_NEAR((ndc.x + 1) * 0.5f * w, wx, 1e-3f);
      EXPECT_NEAR((1 - ndc.y) * 0.5f * h, wy, 1e-3f);  // row 0 is the top
    }
}

TEST(Camera, OrthographicRaysAreParallelAndProjectBack) {
  Camera c;
  c.projection_type = Projection::orthographic;
  c.eye = Vec3(2, 3, 4);
  c.target = Vec3(0, 0, 0);
  c.height = 3.0f;
  const int w = 40, h = 20;
  const Mat4 clip = c.projection(2.0f) * c.view();
  for (float wx : {0.5f, 20.0f, 39.5f})
    for (float wy : {0.5f, 10.0f, 19.5f}) {
      const Ray r = camera_ray(c, w, h, wx, wy);
      EXPECT_NEAR(glm::dot(r.direction, c.forward()), 1.0f, 1e-6f);
      const Vec3 ndc = transform_point(clip, r.at(2.0f));
      EXPECT_NEAR((ndc.x + 1) * 0.5f * w, wx, 1e-3f);
      EXPECT_NEAR((1 - ndc.y) * 0.5f * h, wy, 1e-3f);
    }
  // The view volume is `height` tall: the top and bottom rows are height/2 from the axis.
  const Ray top = camera_ray(c, w, h, 20.0f, 0.0f);
  EXPECT_NEAR(glm::length(top.origin - c.eye), 1.5f, 1e-5f);
}

}  // namespace
