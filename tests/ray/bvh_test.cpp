// tests/ray/bvh_test.cpp — both accelerators (the BVH and Embree) against brute force, and
// watertightness of the triangle test.
//
// Owns: tests of include/shadelab/ray/bvh.hpp, embree_accel.hpp, accelerator.hpp and intersect.hpp.
// Must not touch: library code. The agreement tests run once per accelerator (Embree's are skipped in
// a build without it).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "ray_test_helpers.hpp"
#include "shadelab/core/error.hpp"
#include "shadelab/ray/accelerator.hpp"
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

// An accelerator and brute force agree: both miss, or both hit the same triangle at the same t with
// the same barycentrics (b0, b1, b2), or (a tie at a shared edge) two triangles at the same distance.
// Embree's arithmetic differs from the watertight test's, hence 1e-5 on t (relative to the scene's
// unit size or to t, whichever is larger: the error is one of the coordinates) and 1e-4 on b.
::testing::AssertionResult same_hit(const TriangleHit& fast, const TriangleHit& brute) {
  if (fast.found() != brute.found())
    return ::testing::AssertionFailure() << "accelerator found " << fast.found() << ", brute force found " << brute.found();
  if (!fast.found()) return ::testing::AssertionSuccess();
  const bool same_t = std::abs(fast.t - brute.t) <= 1e-5f * std::max(1.0f, std::abs(brute.t));
  if (fast.triangle == brute.triangle && same_t && glm::length(fast.barycentric - brute.barycentric) <= 1e-4f)
    return ::testing::AssertionSuccess();
  if (fast.triangle != brute.triangle && same_t) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "accelerator: triangle " << fast.triangle << " t " << fast.t << " b ("
                                       << fast.barycentric.x << ", " << fast.barycentric.y << ", " << fast.barycentric.z
                                       << "), brute force: triangle " << brute.triangle << " t " << brute.t << " b ("
                                       << brute.barycentric.x << ", " << brute.barycentric.y << ", " << brute.barycentric.z
                                       << ")";
}

// The accelerators under test, by the name RenderSettings gives them.
class Accelerators : public ::testing::TestWithParam<Accelerator> {
 protected:
  void SetUp() override {
    if (GetParam() == Accelerator::embree && !embree_available()) GTEST_SKIP() << "built without Embree";
  }
  SceneAccelerator build(const std::vector<WorldTriangle>& tris) const {
    SceneAccelerator a(tris, GetParam(), 2);
    EXPECT_EQ(a.kind(), GetParam());
    return a;
  }
  void expect_agreement(const std::vector<WorldTriangle>& tris, const std::vector<Ray>& rays, int* hits = nullptr) const;
};

void Accelerators::expect_agreement(const std::vector<WorldTriangle>& tris, const std::vector<Ray>& rays, int* hits) const {
  const SceneAccelerator fast = build(tris);
  const BruteForce brute(tris);
  int found = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const TriangleHit a = fast.intersect(rays[i]), b = brute.intersect(rays[i]);
    ASSERT_TRUE(same_hit(a, b)) << "ray " << i;
    found += a.found();
    const TriangleHit ac = fast.intersect(rays[i], {true}), bc = brute.intersect(rays[i], {true});
    ASSERT_TRUE(same_hit(ac, bc)) << "ray " << i << " with back faces culled";
    Ray shortened = rays[i];
    shortened.t_max = b.found() ? 0.5f * b.t + 0.25f : 2.0f;
    ASSERT_EQ(fast.occluded(shortened), brute.occluded(shortened)) << "ray " << i;
    ASSERT_EQ(fast.occluded(rays[i]), b.found()) << "ray " << i;
  }
  if (hits) *hits = found;
}

TEST(Bvh, NodesAre32And128Bytes) {
  EXPECT_EQ(sizeof(LinearBVHNode), 32u);
  EXPECT_EQ(sizeof(WideBVHNode), 128u);
}

TEST_P(Accelerators, RandomTrianglesAndRaysMatchBruteForce) {
  std::mt19937 rng(7);
  const auto tris = random_triangles(rng, 3000);
  std::uniform_real_distribution<float> pos(-1.5f, 1.5f);
  std::vector<Ray> rays;
  for (int i = 0; i < 4000; ++i) rays.push_back(Ray{Vec3(pos(rng), pos(rng), pos(rng)), random_direction(rng)});
  int hits = 0;
  expect_agreement(tris, rays, &hits);
  EXPECT_GT(hits, 1000);  // the test means something only if many rays hit
}

TEST(Bvh, RandomTrianglesGiveABalancedTree) {
  std::mt19937 rng(7);
  const BvhStats stats = Bvh(random_triangles(rng, 3000)).stats();
  EXPECT_LE(stats.max_leaf_triangles, 8u);
  EXPECT_LT(stats.max_depth, 40);
}

TEST_P(Accelerators, SphereMeshMatchesBruteForce) {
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
// kinds may miss (the test is watertight), and the accelerator agrees with brute force on all of them.
TEST_P(Accelerators, GridRaysThroughVerticesAndEdgesHitAndMatchBruteForce) {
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
TEST_P(Accelerators, ClosedSphereHasNoHolesAtEdgesAndVertices) {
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
  const SceneAccelerator fast = build(tris);
  const BruteForce brute(tris);
  int misses_fast = 0, misses_brute = 0, rays = 0;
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
      misses_fast += !fast.intersect(ray).found();
      misses_brute += !brute.intersect(ray).found();
    }
  }
  EXPECT_GT(rays, 7000);
  EXPECT_EQ(misses_fast, 0) << "of " << rays << " rays";
  EXPECT_EQ(misses_brute, 0) << "of " << rays << " rays";
}

// The 4-wide tree the queries traverse holds every triangle exactly once, each inside the box of the
// slot that leads to it, and every inner node is reached from exactly one slot.
TEST(Bvh, WideNodesHoldEveryTriangleOnceInsideTheirBoxes) {
  std::mt19937 rng(17);
  const auto tris = random_triangles(rng, 5000);
  const Bvh bvh(tris, 2);
  const auto wide = bvh.wide_nodes();
  ASSERT_FALSE(wide.empty());
  std::vector<int> leaf_seen(tris.size(), 0), node_seen(wide.size(), 0);
  node_seen[0] = 1;
  for (const WideBVHNode& n : wide)
    for (int i = 0; i < 4; ++i) {
      if (n.lower[0][i] > n.upper[0][i]) {  // an empty slot
        EXPECT_EQ(n.triangle_count[i], 0);
        continue;
      }
      if (n.triangle_count[i] == 0) {
        ASSERT_LT(n.child[i], wide.size());
        ++node_seen[n.child[i]];
        const WideBVHNode& c = wide[n.child[i]];
        for (int j = 0; j < 4; ++j)
          for (int k = 0; k < 3; ++k) {
            if (c.lower[k][j] > c.upper[k][j]) continue;
            EXPECT_GE(c.lower[k][j], n.lower[k][i]);
            EXPECT_LE(c.upper[k][j], n.upper[k][i]);
          }
      } else {
        EXPECT_LE(n.triangle_count[i], 8);
        for (std::uint32_t t = n.child[i]; t < n.child[i] + n.triangle_count[i]; ++t) {
          ASSERT_LT(t, tris.size());
          ++leaf_seen[t];
        }
      }
    }
  for (std::size_t t = 0; t < tris.size(); ++t) EXPECT_EQ(leaf_seen[t], 1) << "triangle " << t << " (leaf order)";
  for (std::size_t n = 0; n < wide.size(); ++n) EXPECT_EQ(node_seen[n], 1) << "node " << n;
  EXPECT_LT(wide.size(), bvh.nodes().size() / 2) << "four slots per node, most of them used";
}

// The build splits large subtrees over threads; the tree must not depend on how many.
TEST(Bvh, ParallelBuildEqualsSerialBuild) {
  std::mt19937 rng(13);
  const auto tris = random_triangles(rng, 60000);
  const Bvh one(tris, 1), four(tris, 4);
  ASSERT_EQ(one.nodes().size(), four.nodes().size());
  EXPECT_EQ(std::memcmp(one.nodes().data(), four.nodes().data(), one.nodes().size_bytes()), 0);
  ASSERT_EQ(one.wide_nodes().size(), four.wide_nodes().size());
  EXPECT_EQ(std::memcmp(one.wide_nodes().data(), four.wide_nodes().data(), one.wide_nodes().size_bytes()), 0);
}

TEST_P(Accelerators, EmptyAndDegenerateInput) {
  const SceneAccelerator empty = build({});
  EXPECT_FALSE(empty.intersect(Ray{}).found());
  EXPECT_FALSE(empty.occluded(Ray{}));
  // Many identical triangles (no plane separates their centroids) still build and are found.
  std::vector<WorldTriangle> same(100, WorldTriangle{Vec3(-1, -1, -2), Vec3(1, -1, -2), Vec3(0, 1, -2)});
  const SceneAccelerator fast = build(same);
  const TriangleHit hit = fast.intersect(Ray{Vec3(0.0f), Vec3(0, 0, -1)});
  ASSERT_TRUE(hit.found());
  EXPECT_FLOAT_EQ(hit.t, 2.0f);
  // A triangle with all three corners in one point, and one with three collinear corners: never hit.
  const SceneAccelerator degenerate = build({WorldTriangle{Vec3(0, 0, -1), Vec3(0, 0, -1), Vec3(0, 0, -1)},
                                             WorldTriangle{Vec3(-1, 0, -1), Vec3(0, 0, -1), Vec3(1, 0, -1)}});
  EXPECT_FALSE(degenerate.intersect(Ray{Vec3(0.0f), Vec3(0, 0, -1)}).found());
  EXPECT_FALSE(degenerate.occluded(Ray{Vec3(0.0f), Vec3(0, 0, -1)}));
}

// One triangle, seen from each side: the barycentrics weigh (p0, p1, p2) and reproduce the hit point,
// culling drops exactly the side its CCW normal faces away from, occlusion ignores facing and stops
// at t_max, and t_min skips the hit.
TEST_P(Accelerators, OneTriangleBarycentricsFacingAndRayInterval) {
  const WorldTriangle tri{Vec3(-1, -1, -3), Vec3(2, -1, -3), Vec3(0, 2, -3)};  // CCW seen from +z
  const SceneAccelerator fast = build({tri});
  const Vec3 target(0.3f, 0.1f, -3.0f);
  const Ray front = ray_through(Vec3(0.1f, 0.2f, 0.0f), target);
  const Ray back = ray_through(Vec3(0.2f, -0.1f, -6.0f), target);
  for (const Ray& ray : {front, back}) {
    const TriangleHit hit = fast.intersect(ray);
    ASSERT_TRUE(hit.found());
    EXPECT_EQ(hit.triangle, 0u);
    const Vec3 p = hit.barycentric.x * tri.p0 + hit.barycentric.y * tri.p1 + hit.barycentric.z * tri.p2;
    EXPECT_NEAR(glm::length(p - target), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(ray.at(hit.t) - target), 0.0f, 1e-5f);
    EXPECT_TRUE(fast.occluded(ray));
    Ray short_of_it = ray;
    short_of_it.t_max = 0.9f * hit.t;
    EXPECT_FALSE(fast.occluded(short_of_it));
    EXPECT_FALSE(fast.intersect(short_of_it).found());
    Ray past_it = ray;
    past_it.t_min = 1.1f * hit.t;
    EXPECT_FALSE(fast.intersect(past_it).found());
  }
  EXPECT_TRUE(fast.intersect(front, {true}).found());
  EXPECT_FALSE(fast.intersect(back, {true}).found()) << "the back face was not culled";
  // A back face in front of a front face: culling sees through it to the one behind.
  const SceneAccelerator two = build({WorldTriangle{tri.p0 + Vec3(0, 0, 1), tri.p2 + Vec3(0, 0, 1), tri.p1 + Vec3(0, 0, 1)}, tri});
  EXPECT_EQ(two.intersect(front).triangle, 0u);
  const TriangleHit culled = two.intersect(front, {true});
  EXPECT_EQ(culled.triangle, 1u);
  EXPECT_NEAR(glm::length(front.at(culled.t) - target), 0.0f, 1e-5f);
}

INSTANTIATE_TEST_SUITE_P(, Accelerators, ::testing::Values(Accelerator::bvh, Accelerator::embree),
                         [](const ::testing::TestParamInfo<Accelerator>& info) { return std::string(to_string(info.param)); });

// The default is Embree where it is built in, else the BVH; asking for a missing Embree is a user's
// mistake, reported as such.
TEST(AcceleratorChoice, AutomaticChoiceAndMissingEmbree) {
  const SceneAccelerator chosen({}, Accelerator::automatic);
  EXPECT_EQ(chosen.kind(), embree_available() ? Accelerator::embree : Accelerator::bvh);
  EXPECT_EQ(SceneAccelerator({}, Accelerator::bvh).kind(), Accelerator::bvh);
  if (!embree_available()) {
    EXPECT_THROW(SceneAccelerator({}, Accelerator::embree), InputError);
  }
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
