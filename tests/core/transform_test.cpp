// Transforms against their OpenGL definitions, worked out by hand.
#include <gtest/gtest.h>

#include "shadelab/core/ray.hpp"
#include "shadelab/core/transform.hpp"

namespace {

using namespace shadelab;

void expect_near(Vec3 a, Vec3 b, float eps = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

TEST(Transform, TranslateIsTheFourthColumnAndLeavesDirections) {
  const Mat4 t = translate(Vec3(1, 2, 3));
  EXPECT_EQ(t[3], Vec4(1, 2, 3, 1));  // column-major: column 3 is the translation
  expect_near(transform_point(t, Vec3(1, 1, 1)), Vec3(2, 3, 4));
  expect_near(transform_direction(t, Vec3(1, 1, 1)), Vec3(1, 1, 1));  // w = 0: not moved
}

TEST(Transform, RotateIsGlRotateCounterClockwiseLookingDownTheAxis) {
  // glRotate(90, 0, 1, 0): +X goes to -Z, +Z to +X.
  expect_near(transform_point(rotate(90, Vec3(0, 1, 0)), Vec3(1, 0, 0)), Vec3(0, 0, -1));
  expect_near(transform_point(rotate(90, Vec3(0, 1, 0)), Vec3(0, 0, 1)), Vec3(1, 0, 0));
  // About +Z: +X goes to +Y. The axis is normalised first.
  expect_near(transform_point(rotate(90, Vec3(0, 0, 5)), Vec3(1, 0, 0)), Vec3(0, 1, 0));
  // 120 degrees about (1,1,1) cycles the axes.
  expect_near(transform_point(rotate(120, Vec3(1, 1, 1)), Vec3(1, 0, 0)), Vec3(0, 1, 0));
}

TEST(Transform, ScaleThenRotateThenTranslate) {
  const Mat4 m = translate(Vec3(0, 0, 1)) * rotate(90, Vec3(0, 0, 1)) * scale(Vec3(2, 1, 1));
  // (1,0,0) -> scale (2,0,0) -> rotate (0,2,0) -> translate (0,2,1)
  expect_near(transform_point(m, Vec3(1, 0, 0)), Vec3(0, 2, 1));
}

TEST(Transform, LookAtPutsTheEyeAtTheOriginLookingDownMinusZ) {
  const Mat4 v = look_at(Vec3(3, 4, 5), Vec3(3, 4, 0), Vec3(0, 1, 0));
  expect_near(transform_point(v, Vec3(3, 4, 5)), Vec3(0, 0, 0));
  expect_near(transform_point(v, Vec3(3, 4, 0)), Vec3(0, 0, -5));
  expect_near(transform_point(v, Vec3(3, 5, 5)), Vec3(0, 1, 0));  // up stays up
  expect_near(transform_point(v, Vec3(4, 4, 5)), Vec3(1, 0, 0));  // right is +x
}

TEST(Transform, PerspectiveUsesOpenGlClipConventions) {
  const float n = 0.5f, f = 20.0f;
  const Mat4 p = perspective(90.0f, 2.0f, n, f);
  // gluPerspective: f' = cot(fov/2) = 1; m00 = f'/aspect, m11 = f', m22 = (f+n)/(n-f), m32 = 2fn/(n-f), m23 = -1.
  EXPECT_NEAR(p[0][0], 0.5f, 1e-6f);
  EXPECT_NEAR(p[1][1], 1.0f, 1e-6f);
  EXPECT_NEAR(p[2][2], (f + n) / (n - f), 1e-6f);
  EXPECT_NEAR(p[3][2], 2 * f * n / (n - f), 1e-6f);
  EXPECT_EQ(p[2][3], -1.0f);
  EXPECT_NEAR(transform_point(p, Vec3(0, 0, -n)).z, -1.0f, 1e-5f);  // near -> z_ndc = -1
  EXPECT_NEAR(transform_point(p, Vec3(0, 0, -f)).z, 1.0f, 1e-5f);   // far  -> z_ndc = +1
  // A point on the edge of the 90-degree vertical view lands on y_ndc = 1.
  EXPECT_NEAR(transform_point(p, Vec3(0, 3, -3)).y, 1.0f, 1e-5f);
}

TEST(Transform, HomogeneousDivide) {
  expect_near(homogeneous_divide(Vec4(2, 4, 6, 2)), Vec3(1, 2, 3));
}

TEST(Transform, NormalMatrixKeepsNormalsPerpendicularUnderNonUniformScale) {
  // A plane x + y = 0 has normal (1,1,0) and tangent (1,-1,0). Scale x by 4.
  const Mat4 m = scale(Vec3(4, 1, 1));
  const Vec3 tangent = transform_direction(m, Vec3(1, -1, 0));
  const Vec3 n = glm::normalize(normal_matrix(m) * Vec3(1, 1, 0));
  EXPECT_NEAR(glm::dot(n, tangent), 0.0f, 1e-6f);
  expect_near(n, glm::normalize(Vec3(0.25f, 1, 0)));
  // Transforming the normal like a direction would be wrong: not perpendicular any more.
  EXPECT_GT(std::abs(glm::dot(transform_direction(m, Vec3(1, 1, 0)), tangent)), 1.0f);
}

TEST(Ray, PointAtParameter) {
  const Ray r = ray_through(Vec3(1, 0, 0), Vec3(1, 0, -4));
  expect_near(r.direction, Vec3(0, 0, -1));
  expect_near(r.at(2.5f), Vec3(1, 0, -2.5f));
  EXPECT_NEAR(glm::length(ray_through(Vec3(0), Vec3(3, 4, 0)).direction), 1.0f, 1e-7f);
}

}  // namespace
