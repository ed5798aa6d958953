// tests/ray/bvh_test.cpp — the BVH against brute force, and watertightness of the triangle test.
//
// Owns: tests of include/shadelab/ray/bvh.hpp and intersect.hpp. Must not touch: library code.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "ray_test_helpers.hpp"
#include "shadelab/ray/bvh.hpp"
#include "shadelab/ray/world.hpp"

namespace {

using namespace shadelab;

std::vector<WorldTriangle> triangles_of(const Mesh& mesh, const Mat4& transform = Mat4(1.0f)) {
  std::vector<WorldTriangle> out;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    out.push_back({transform_point(transform, mesh.positions[mesh.indices[3 * t]]),
                   transform_point(transform, mesh.positions[mesh.indices[3 * t + 1]]),
                   transform_point(transform, mesh.positions[mesh.indices[3 * t + 2]])});
  return out;
}

std::vector<WorldTriangle> random_triangles(std::mt19937& rng, int count) {
  std::uniform_real_distribution<float> pos(-1.0f, 1.0f), size(0.01f, 0.3f);
  std::vector<WorldTriangle> out;
  for (int i = 0; i < count; ++i) {
    const Vec3 c(pos(rng), pos(rng), pos(rng));
    const float s = size(rng);
    out.push_back({c + s * Vec3(pos(rng), pos(rng), pos(rng)), c + s * Vec3(pos(rng), pos(rng), pos(rng)),
                   c + s * Vec3(pos(rng), pos(rng), pos(rng))});
  }
  return out;
}

Vec3 random_direction(std::mt19937& rng) {
  std::normal_distribution<float> n;
  for (;;) {
    const Vec3 d(n(rng), n(rng), n(rng));
    if (glm::length(d) > 1e-3f) return glm::normalize(d);
  }
}

// BVH and brute force agree: both miss, or both hit the same triangle, or (a tie at a shared edge)
// two triangles at the same distance within 1e-6 relative.
::testing::AssertionResult same_hit(const TriangleHit& bvh, const TriangleHit& brute) {
  if (bvh.found() != brute.found())
    return ::testing::AssertionFailure() << "bvh found " << bvh.found() << ", brute force found " << brute.found();
  if (!bvh.found() || bvh.triangle == brute.triangle) return ::testing::AssertionSuccess();
  if (std::abs(bvh.t - brute.t) <= 1e-6f * std::abs(brute.t)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "bvh: triangle " << bvh.triangle << " t " << bvh.t << ", brute force: triangle "
                                       << brute.triangle << " t " << brute.t;
}

void expect_agreement(const std::vector<WorldTriangle>& tris, const std::vector<Ray>& rays, int* hits = nullptr) {
  const Bvh bvh(tris, 2);
  const BruteForce brute(tris);
  int found = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const TriangleHit a = bvh.intersect(rays[i]), b = brute.intersect(rays[i]);
    ASSERT_TRUE(same_hit(a, b)) << "ray " << i;
    found += a.found();
    const TriangleHit ac = bvh.intersect(rays[i], {true}), bc = brute.intersect(rays[i], {true});
    ASSERT_TRUE(same_hit(ac, bc)) << "ray " << i << " with back faces culled";
    Ray shortened = rays[i];
    shortened.t_max = b.found() ? 0.5f * b.t + 0.25f : 2.0f;
    ASSERT_EQ(bvh.occluded(shortened), brute.occluded(shortened)) << "ray " << i;
    ASSERT_EQ(bvh.occluded(rays[i]), b.found()) << "ray " << i;
  }
  if (hits) *hits = found;
}

TEST(Bvh, NodeIs32Bytes) { EXPECT_EQ(sizeof(LinearBVHNode), 32u); }

TEST(Bvh, RandomTrianglesAndRaysMatchBruteForce) {
  std::mt19937 rng(7);
  const auto tris = random_triangles(rng, 3000);
  std::uniform_real_distribution<float> pos(-1.5f, 1.5f);
  std::vector<Ray> rays;
  for (int i = 0; i < 4000; ++i) rays.push_back(Ray{Vec3(pos(rng), pos(rng), pos(rng)), random_direction(rng)});
  int hits = 0;
  expect_agreement(tris, rays, &hits);
  EXPECT_GT(hits, 1000);  // the test means something only if many rays hit

  const BvhStats stats = Bvh(tris).stats();
  EXPECT_LE(stats.max_leaf_triangles, 8u);
  EXPECT_LT(stats.max_depth, 40);
}

TEST(Bvh, SphereMeshMatchesBruteForce) {
  const auto tris = triangles_of(make_sphere(1.0f, 48, 24), translate(Vec3(0.2f, -0.1f, 0.3f)) *
                                                               rotate(25.0f, Vec3(1, 2, 3)) * scale(Vec3(1.0f, 0.7f, 1.3f)));
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> pos(-2.0f, 2.0f);
  std::vector<Ray> rays;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 o(pos(rng), pos(rng), pos(rng));
    // Half aimed at the sphere so that most hit, half anywhere.
    rays.push_back(Ray{o, i % 2 ? random_direction(rng) : glm::normalize(Vec3(pos(rng), pos(rng), pos(rng)) * 0.5f - o)});
  }
  expect_agreement(tris, rays);
}

// A regular grid (shared edges and vertices at exactly representable coordinates): rays straight down
// through every interior vertex and through points exactly on every interior edge, rays at an angle
// through the same points, and rays lying in the plane along the grid lines. None of the first two
// kinds may miss (the test is watertight), and the BVH agrees with brute force on all of them.
TEST(Bvh, GridRaysThroughVerticesAndEdgesHitAndMatchBruteForce) {
  constexpr int n = 16;
  const Mesh grid = make_plane(Vec2(2.0f), n, n);  // vertices at multiples of 1/8
  const auto tris = triangles_of(grid);
  std::vector<Ray> through;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> tilt(-0.7f, 0.7f);
  auto coord = [](int i) { return 2.0f * (static_cast<float>(i) / n - 0.5f); };
  for (int i = 1; i < n; ++i)
    for (int k = 1; k < n; ++k) {
      const Vec3 vertex(coord(i), 0.0f, coord(k));
      const Vec3 on_x_edge(coord(i) + 0.0625f, 0.0f, coord(k));  // along an edge of constant z
      const Vec3 on_z_edge(coord(i), 0.0f, coord(k) + 0.03125f);
      const Vec3 on_diagonal(coord(i) + 0.0625f, 0.0f, coord(k) + 0.0625f);  // the quad's diagonal a–c
      for (Vec3 p : {vertex, on_x_edge, on_z_edge, on_diagonal}) {
        through.push_back(Ray{p + Vec3(0, 1, 0), Vec3(0, -1, 0)});
        through.push_back(Ray{p - Vec3(0, 1, 0), Vec3(0, 1, 0)});
        const Vec3 o = p + Vec3(tilt(rng), 1.0f, tilt(rng));
        through.push_back(Ray{o, glm::normalize(p - o)});
      }
    }
  int hits = 0;
  expect_agreement(tris, through, &hits);
  EXPECT_EQ(hits, static_cast<int>(through.size())) << "rays through shared vertices or edges slipped through";

  std::vector<Ray> along;  // in the plane of the triangles: no hit for either
  for (int i = 0; i <= n; ++i) {
    along.push_back(Ray{Vec3(-2.0f, 0.0f, coord(i)), Vec3(1, 0, 0)});
    along.push_back(Ray{Vec3(coord(i), 0.0f, -2.0f), Vec3(0, 0, 1)});
  }
  expect_agreement(tris, along);
}

// Rays from outside a closed tessellated sphere through each of its vertices (the poles included,
// shared by U triangles) and edge midpoints, on toward the centre: every one must hit.
TEST(Bvh, ClosedSphereHasNoHolesAtEdgesAndVertices) {
  const Mat4 placement = translate(Vec3(0.3f, 0.1f, -0.2f)) * rotate(33.0f, Vec3(0.3f, 1.0f, 0.2f));
  const Mesh sphere = make_sphere(1.0f, 40, 20);
  const auto tris = triangles_of(sphere, placement);
  const Vec3 centre = transform_point(placement, Vec3(0.0f));
  std::vector<Vec3> targets;
  for (const WorldTriangle& t : tris) {
    targets.push_back(t.p0);
    targets.push_back(0.5f * (t.p0 + t.p1));
    targets.push_back(0.5f * (t.p1 + t.p2));
    targets.push_back(0.5f * (t.p2 + t.p0));
  }
  const Bvh bvh(tris, 2);
  const BruteForce brute(tris);
  int misses_bvh = 0, misses_brute = 0, rays = 0;
  std::mt19937 rng(5);
  for (const Vec3& target : targets) {
    // From outside, through the target toward (and past) the centre, and from random outside points
    // that see the target's side of the sphere: each ray crosses the surface at the target, not at a
    // grazing angle (where a ray through a silhouette edge may rightly miss).
    std::vector<Vec3> origins{centre + 3.0f * (target - centre)};
    for (int j = 0; j < 2; ++j) origins.push_back(centre + 3.0f * random_direction(rng));
    for (const Vec3& o : origins) {
      if (glm::dot(glm::normalize(target - centre), glm::normalize(o - target)) < 0.2f) continue;
      const Ray ray{o, glm::normalize(target - o)};
      ++rays;
      misses_bvh += !bvh.intersect(ray).found();
      misses_brute += !brute.intersect(ray).found();
    }
  }
  EXPECT_GT(rays, 7000);
  EXPECT_EQ(misses_bvh, 0) << "of " << rays << " rays";
  EXPECT_EQ(misses_brute, 0) << "of " << rays << " rays";
}

// The build splits large subtrees over threads; the tree must not depend on how many.
TEST(Bvh, ParallelBuildEqualsSerialBuild) {
  std::mt19937 rng(13);
  const auto tris = random_triangles(rng, 60000);
  const Bvh one(tris, 1), four(tris, 4);
  ASSERT_EQ(one.nodes().size(), four.nodes().size());
  EXPECT_EQ(std::memcmp(one.nodes().data(), four.nodes().data(), one.nodes().size_bytes()), 0);
}

TEST(Bvh, EmptyAndDegenerateInput) {
  const Bvh empty(std::vector<WorldTriangle>{});
  EXPECT_FALSE(empty.intersect(Ray{}).found());
  EXPECT_FALSE(empty.occluded(Ray{}));
  // Many identical triangles (no plane separates their centroids) still build and are found.
  std::vector<WorldTriangle> same(100, WorldTriangle{Vec3(-1, -1, -2), Vec3(1, -1, -2), Vec3(0, 1, -2)});
  const Bvh bvh(same);
  const TriangleHit hit = bvh.intersect(Ray{Vec3(0.0f), Vec3(0, 0, -1)});
  ASSERT_TRUE(hit.found());
  EXPECT_FLOAT_EQ(hit.t, 2.0f);
}

// Barycentrics weigh p0, p1, p2 and reproduce the hit point.
TEST(Intersect, BarycentricsReproduceTheHitPoint) {
  const WorldTriangle tri{Vec3(-1, -1, -3), Vec3(2, -1, -3), Vec3(0, 2, -3)};
  const Ray ray = ray_through(Vec3(0.1f, 0.2f, 0.0f), Vec3(0.3f, 0.1f, -3.0f));
  TriangleIntersection x;
  ASSERT_TRUE(intersect_triangle(WatertightRay(ray), tri.p0, tri.p1, tri.p2, 0.0f, 100.0f, x));
  const Vec3 p = x.barycentric.x * tri.p0 + x.barycentric.y * tri.p1 + x.barycentric.z * tri.p2;
  EXPECT_NEAR(glm::length(p - ray.at(x.t)), 0.0f, 1e-5f);
  EXPECT_NEAR(x.barycentric.x + x.barycentric.y + x.barycentric.z, 1.0f, 1e-6f);
  EXPECT_NEAR(p.x, 0.3f, 1e-5f);
  EXPECT_NEAR(p.y, 0.1f, 1e-5f);
  // Both windings hit; culling drops the one facing away.
  EXPECT_TRUE(intersect_triangle(WatertightRay(ray), tri.p0, tri.p2, tri.p1, 0.0f, 100.0f, x));
  EXPECT_FALSE(is_back_facing(tri, ray.direction));
  EXPECT_TRUE(is_back_facing(WorldTriangle{tri.p0, tri.p2, tri.p1}, ray.direction));
}

}  // namespace
