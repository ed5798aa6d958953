// tests/scene/primitives_test.cpp — the primitives against the formulas of SCENE_FORMAT.md: vertex
// and index order, positions, analytic normals, uvs, counter-clockwise outward winding.
#include <algorithm>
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
  ASSERT_EQ(m.vertex_count(), 5u * 3u);  // columns i = 0..U, the last one the seam
  // Vertex (i, j) at i(V+1)+j: u = 2πi/U, v = πj/V − π/2, texture coordinates (i/U, j/V).
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 2; ++j) {
      const double u = 2.0 * kPiD * i / 4, v = kPiD * j / 2 - kPiD / 2;
      const Vec3 n(DVec3(std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u)));
      const std::size_t index = static_cast<std::size_t>(i * 3 + j);
      EXPECT_TRUE(near_vec(m.normals[index], n, 1e-7f));
      EXPECT_TRUE(near_vec(m.positions[index], r * n, 1e-6f));
      EXPECT_EQ(m.uvs[index], Vec2(i / 4.0f, j / 2.0f)) << "vertex " << index;
    }
  EXPECT_TRUE(near_vec(m.positions[0], Vec3(0, -r, 0), 1e-6f));  // j = 0 is the south pole
  EXPECT_TRUE(near_vec(m.positions[4], Vec3(0, 0, r), 1e-6f));   // (1, 1): u = π/2 on the equator
  // The seam column repeats column 0's positions and normals exactly, with texture u = 1.
  for (std::size_t j = 0; j <= 2; ++j) {
    EXPECT_EQ(m.positions[12 + j], m.positions[j]);
    EXPECT_EQ(m.normals[12 + j], m.normals[j]);
    EXPECT_EQ(m.uvs[12 + j], Vec2(1.0f, m.uvs[j].y));
  }
  // With V = 2, each column keeps (a, c, b) at j = 1 and (a, d, c) at j = 0: 2 triangles per column.
  ASSERT_EQ(m.triangle_count(), 8u);
  EXPECT_EQ(triangle(m, 0), (std::vector<std::uint32_t>{0, 1, 4}));  // i = 0, j = 0: (a, d, c)
  EXPECT_EQ(triangle(m, 1), (std::vector<std::uint32_t>{1, 5, 4}));  // i = 0, j = 1: (a, c, b)
  EXPECT_EQ(triangle(m, 6), (std::vector<std::uint32_t>{9, 10, 13}));  // i = 3: i′ = 4, the seam column
  EXPECT_EQ(triangle(m, 7), (std::vector<std::uint32_t>{10, 14, 13}));
  expect_unit_normals_and_ccw_winding(m);
}

// Texture u grows by 1/U across every triangle of the sphere and the torus, the last column
// included: no triangle runs from (U−1)/U back to 0 and squeezes the texture, mirrored, into a strip.
TEST(Primitives, TextureCoordinatesNeverRunBackwardsAcrossTheSeam) {
  const auto expect_forward = [](const Mesh& m, int nu, int nv, bool v_wraps) {
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      float u_min = 2, u_max = -1, v_min = 2, v_max = -1;
      for (std::uint32_t v : triangle(m, t)) {
        u_min = std::min(u_min, m.uvs[v].x), u_max = std::max(u_max, m.uvs[v].x);
        v_min = std::min(v_min, m.uvs[v].y), v_max = std::max(v_max, m.uvs[v].y);
      }
      EXPECT_NEAR(u_max - u_min, 1.0f / nu, 1e-6f) << "triangle " << t;
      if (v_wraps) {
        EXPECT_NEAR(v_max - v_min, 1.0f / nv, 1e-6f) << "triangle " << t;
      }
      EXPECT_LE(v_max - v_min, 1.0f / nv + 1e-6f) << "triangle " << t;
    }
  };
  expect_forward(make_sphere(1.0f, 32, 16), 32, 16, false);
  expect_forward(make_torus(1.0f, 0.4f, 12, 8), 12, 8, true);
}

TEST(Primitives, SphereTriangleCountOmitsThePoleTriangles) {
  const Mesh m = make_sphere(1.0f, 32, 16);
  EXPECT_EQ(m.vertex_count(), 33u * 17u);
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
  ASSERT_EQ(m.vertex_count(), 5u * 4u);  // (U+1)(V+1): column U and row V are the seams
  ASSERT_EQ(m.triangle_count(), 24u);    // U·V·2, as the shared-vertex torus
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const double u = 2.0 * kPiD * i / nu, v = 2.0 * kPiD * j / nv;
      const DVec3 p((big_r + small_r * std::cos(v)) * std::cos(u), small_r * std::sin(v),
                    (big_r + small_r * std::cos(v)) * std::sin(u));
      const DVec3 n(std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u));
      const std::size_t index = static_cast<std::size_t>(i * (nv + 1) + j);
      EXPECT_TRUE(near_vec(m.positions[index], Vec3(p), 1e-6f));
      EXPECT_TRUE(near_vec(m.normals[index], Vec3(n), 1e-6f));
      EXPECT_EQ(m.uvs[index], Vec2(float(i) / nu, float(j) / nv)) << "vertex " << index;
    }
  // The seams repeat column 0 and row 0 exactly (computed at u = 0 and v = 0).
  const auto at = [&](int i, int j) { return static_cast<std::size_t>(i * (nv + 1) + j); };
  for (int j = 0; j <= nv; ++j) {
    EXPECT_EQ(m.positions[at(nu, j)], m.positions[at(0, j)]);
    EXPECT_EQ(m.normals[at(nu, j)], m.normals[at(0, j)]);
  }
  for (int i = 0; i <= nu; ++i) {
    EXPECT_EQ(m.positions[at(i, nv)], m.positions[at(i, 0)]);
    EXPECT_EQ(m.normals[at(i, nv)], m.normals[at(i, 0)]);
  }
  // Quad (0, 0): a = 0, b = 4, c = 5, d = 1 → (a, d, c), (a, c, b). The last quad (3, 2) reaches
  // both seams: a = 14, b = 18, c = 19, d = 15.
  EXPECT_EQ(triangle(m, 0), (std::vector<std::uint32_t>{0, 1, 5}));
  EXPECT_EQ(triangle(m, 1), (std::vector<std::uint32_t>{0, 5, 4}));
  EXPECT_EQ(triangle(m, 22), (std::vector<std::uint32_t>{14, 15, 19}));
  EXPECT_EQ(triangle(m, 23), (std::vector<std::uint32_t>{14, 19, 18}));
  expect_unit_normals_and_ccw_winding(make_torus(1.0f, 0.4f, 64, 32));
}

// The triangles, their order and their corners' positions and normals are those of the
// shared-vertex torus of U·V vertices (vertex (i mod U, j mod V) at index (i mod U)·V + (j mod V)),
// the benchmark mesh of the peers: only the numbering differs.
TEST(Primitives, TorusTrianglesAreThoseOfTheSharedVertexTorus) {
  const int nu = 7, nv = 5;
  const float big_r = 1.0f, small_r = 0.4f;  // the radii as the function receives them, then in double
  const Mesh m = make_torus(big_r, small_r, nu, nv);
  ASSERT_EQ(m.triangle_count(), static_cast<std::size_t>(nu * nv * 2));
  std::size_t t = 0;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
      for (const auto& corners : {std::vector<std::pair<int, int>>{{i, j}, {i, j + 1}, {i + 1, j + 1}},
                                  std::vector<std::pair<int, int>>{{i, j}, {i + 1, j + 1}, {i + 1, j}}}) {
        const auto tri = triangle(m, t++);
        for (std::size_t k = 0; k < 3; ++k) {
          const double u = 2.0 * kPiD * (corners[k].first % nu) / nu, v = 2.0 * kPiD * (corners[k].second % nv) / nv;
          const double ring = double(big_r) + double(small_r) * std::cos(v);
          const Vec3 p(DVec3(ring * std::cos(u), double(small_r) * std::sin(v), ring * std::sin(u)));
          const Vec3 n(DVec3(std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u)));
          EXPECT_EQ(m.positions[tri[k]], p) << "triangle " << t - 1 << " corner " << k;
          EXPECT_EQ(m.normals[tri[k]], n) << "triangle " << t - 1 << " corner " << k;
        }
      }
}

}  // namespace
}  // namespace shadelab
