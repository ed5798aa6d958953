// tests/scene/primitives_test.cpp — the primitives against the formulas of SCENE_FORMAT.md: vertex
// and index order, positions, analytic normals, uvs, counter-clockwise outward winding.
#include <cmath>
#include <vector>

#include "scene_test_helpers.hpp"
#include "shadelab/scene/primitives.hpp"

namespace shadelab {
namespace {

using test::near_vec;

std::vector<std::uint32_t> triangle(const Mesh& m, std::size_t t) {
  return {m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]};
}

// Every normal unit length, and every triangle wound counter-clockwise seen from where its vertex
// normals point (its geometric normal agrees with them).
void expect_unit_normals_and_ccw_winding(const Mesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (const Vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3 g = face_normal(m, t);
    for (std::uint32_t v : triangle(m, t)) EXPECT_GT(glm::dot(g, m.normals[v]), 0.0f) << "triangle " << t;
  }
}

TEST(Primitives, PlaneTwoByOne) {
  const Mesh m = make_plane(Vec2(4.0f, 2.0f), 2, 1);
  ASSERT_EQ(m.vertex_count(), 6u);
  // Vertex (i, k) at index i(nz+1)+k, P = (sx(i/nx − ½), 0, sz(k/nz − ½)).
  EXPECT_TRUE(near_vec(m.positions[0], Vec3(-2, 0, -1)));
  EXPECT_TRUE(near_vec(m.positions[1], Vec3(-2, 0, 1)));
  EXPECT_TRUE(near_vec(m.positions[2], Vec3(0, 0, -1)));
  EXPECT_TRUE(near_vec(m.positions[5], Vec3(2, 0, 1)));
  EXPECT_TRUE(near_vec(m.uvs[3], Vec2(0.5f, 1.0f)));
  // Quad (i, k): (a, d, c), (a, c, b); a = i(nz+1)+k, b = (i+1)(nz+1)+k, c = b+1, d = a+1.
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4}));
  for (const Vec3& n : m.normals) EXPECT_EQ(n, Vec3(0, 1, 0));
  for (std::size_t t = 0; t < m.triangle_count(); ++t) EXPECT_TRUE(near_vec(face_normal(m, t), Vec3(0, 1, 0)));
  expect_unit_normals_and_ccw_winding(m);
}

TEST(Primitives, SphereFourByTwo) {
  const float r = 2.0f;
  const Mesh m = make_sphere(r, 4, 2);
  ASSERT_EQ(m.vertex_count(), 4u * 3u);
  // Vertex (i, j) at i(V+1)+j: u = 2πi/U, v = πj/V − π/2.
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j <= 2; ++j) {
      const double u = 2.0 * kPiD * i / 4, v = kPiD * j / 2 - kPiD / 2;
      const Vec3 n(DVec3(std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u)));
      const std::size_t index = static_cast<std::size_t>(i * 3 + j);
      EXPECT_TRUE(near_vec(m.normals[index], n, 1e-7f));
      EXPECT_TRUE(near_vec(m.positions[index], r * n, 1e-6f));
      EXPECT_TRUE(near_vec(m.uvs[index], Vec2(i / 4.0f, j / 2.0f)));
    }
  EXPECT_TRUE(near_vec(m.positions[0], Vec3(0, -r, 0), 1e-6f));  // j = 0 is the south pole
  EXPECT_TRUE(near_vec(m.positions[4], Vec3(0, 0, r), 1e-6f));   // (1, 1): u = π/2 on the equator
  // With V = 2, each column keeps (a, c, b) at j = 1 and (a, d, c) at j = 0: 2 triangles per column.
  ASSERT_EQ(m.triangle_count(), 8u);
  EXPECT_EQ(triangle(m, 0), (std::vector<std::uint32_t>{0, 1, 4}));  // i = 0, j = 0: (a, d, c)
  EXPECT_EQ(triangle(m, 1), (std::vector<std::uint32_t>{1, 5, 4}));  // i = 0, j = 1: (a, c, b)
  EXPECT_EQ(triangle(m, 6), (std::vector<std::uint32_t>{9, 10, 1}));  // i = 3 wraps to i′ = 0
  EXPECT_EQ(triangle(m, 7), (std::vector<std::uint32_t>{10, 2, 1}));
  expect_unit_normals_and_ccw_winding(m);
}

TEST(Primitives, SphereTriangleCountOmitsThePoleTriangles) {
  const Mesh m = make_sphere(1.0f, 32, 16);
  EXPECT_EQ(m.vertex_count(), 32u * 17u);
  EXPECT_EQ(m.triangle_count(), 32u * (2u * 16u - 2u));
  // No triangle collapses to a line.
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const auto v = triangle(m, t);
    const Vec3 c = glm::cross(m.positions[v[1]] - m.positions[v[0]], m.positions[v[2]] - m.positions[v[0]]);
    EXPECT_GT(glm::length(c), 1e-6f);
  }
  expect_unit_normals_and_ccw_winding(m);
  // Outward: every normal points away from the centre.
  for (std::size_t v = 0; v < m.vertex_count(); ++v) EXPECT_TRUE(near_vec(m.normals[v], glm::normalize(m.positions[v]), 1e-5f));
}

TEST(Primitives, CubeFacesInOrderWoundCounterClockwiseFromOutside) {
  const Mesh m = make_cube(2.0f);
  ASSERT_EQ(m.vertex_count(), 24u);
  ASSERT_EQ(m.triangle_count(), 12u);
  const Vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (std::uint32_t f = 0; f < 6; ++f) {
    for (std::uint32_t c = 0; c < 4; ++c) {
      EXPECT_EQ(m.normals[4 * f + c], normals[f]);
      EXPECT_FLOAT_EQ(glm::dot(m.positions[4 * f + c], normals[f]), 1.0f);  // on the face, h = 1
    }
    EXPECT_EQ(triangle(m, 2 * f), (std::vector<std::uint32_t>{4 * f, 4 * f + 1, 4 * f + 2}));
    EXPECT_EQ(triangle(m, 2 * f + 1), (std::vector<std::uint32_t>{4 * f, 4 * f + 2, 4 * f + 3}));
    // The geometric normal is the face normal: counter-clockwise seen from outside.
    EXPECT_TRUE(near_vec(face_normal(m, 2 * f), normals[f]));
    EXPECT_TRUE(near_vec(face_normal(m, 2 * f + 1), normals[f]));
    EXPECT_TRUE(near_vec(m.uvs[4 * f + 0], Vec2(0, 0)));
    EXPECT_TRUE(near_vec(m.uvs[4 * f + 1], Vec2(1, 0)));
    EXPECT_TRUE(near_vec(m.uvs[4 * f + 2], Vec2(1, 1)));
    EXPECT_TRUE(near_vec(m.uvs[4 * f + 3], Vec2(0, 1)));
  }
  // +X: u = −Z, v = +Y, so p0 = h(n − u − v) = (1, −1, 1) and p2 = (1, 1, −1).
  EXPECT_TRUE(near_vec(m.positions[0], Vec3(1, -1, 1)));
  EXPECT_TRUE(near_vec(m.positions[2], Vec3(1, 1, -1)));
  // +Y: u = +X, v = −Z: p0 = (−1, 1, 1).
  EXPECT_TRUE(near_vec(m.positions[8], Vec3(-1, 1, 1)));
  // −Z: u = −X, v = +Y: p1 = h(n + u − v) = (−1, −1, −1).
  EXPECT_TRUE(near_vec(m.positions[21], Vec3(-1, -1, -1)));
}

TEST(Primitives, TorusAgainstTheFormula) {
  const double big_r = 1.5, small_r = 0.5;
  const int nu = 4, nv = 3;
  const Mesh m = make_torus(static_cast<float>(big_r), static_cast<float>(small_r), nu, nv);
  ASSERT_EQ(m.vertex_count(), 12u);
  ASSERT_EQ(m.triangle_count(), 24u);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2.0 * kPiD * i / nu, v = 2.0 * kPiD * j / nv;
      const DVec3 p((big_r + small_r * std::cos(v)) * std::cos(u), small_r * std::sin(v),
                    (big_r + small_r * std::cos(v)) * std::sin(u));
      const DVec3 n(std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u));
      const std::size_t index = static_cast<std::size_t>(i * nv + j);
      EXPECT_TRUE(near_vec(m.positions[index], Vec3(p), 1e-6f));
      EXPECT_TRUE(near_vec(m.normals[index], Vec3(n), 1e-6f));
      EXPECT_TRUE(near_vec(m.uvs[index], Vec2(float(i) / nu, float(j) / nv)));
    }
  // Quad (0, 0): a = 0, b = 3, c = 4, d = 1 → (a, d, c), (a, c, b). The last quad wraps both ways.
  EXPECT_EQ(triangle(m, 0), (std::vector<std::uint32_t>{0, 1, 4}));
  EXPECT_EQ(triangle(m, 1), (std::vector<std::uint32_t>{0, 4, 3}));
  EXPECT_EQ(triangle(m, 22), (std::vector<std::uint32_t>{11, 9, 0}));
  EXPECT_EQ(triangle(m, 23), (std::vector<std::uint32_t>{11, 0, 2}));
  expect_unit_normals_and_ccw_winding(make_torus(1.0f, 0.4f, 64, 32));
}

}  // namespace
}  // namespace shadelab
