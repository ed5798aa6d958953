// shadelab/ray/bvh.hpp — nearest-hit and any-hit queries over world-space triangles.
//
// Owns: the bounding volume hierarchy (binned SAH build into flat 32-byte binary nodes, collapsed into
// 4-wide nodes that the traversal tests with one SIMD slab test) and the brute-force oracle behind
// the same interface (Nori's accel.cpp idea: the simple version stays as the test's
// reference). Must not touch: shading or scenes — it sees only triangles, numbered by their index in
// the span it was built from.
#pragma once

#include <concepts>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "shadelab/core/math.hpp"
#include "shadelab/core/ray.hpp"
#include "shadelab/ray/intersect.hpp"
#include "shadelab/scene/mesh.hpp"

namespace shadelab {

// One triangle in world space, counter-clockwise = front.
struct WorldTriangle {
  Vec3 p0{0.0f}, p1{0.0f}, p2{0.0f};
};

inline constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();

// The nearest hit: which triangle, where along the ray, and the barycentrics (b0, b1, b2) of the
// hit point, which weigh the triangle's vertices p0, p1, p2.
struct TriangleHit {
  std::uint32_t triangle = kNoTriangle;
  float t = std::numeric_limits<float>::infinity();
  Vec3 barycentric{0.0f};
  bool found() const { return triangle != kNoTriangle; }
};

struct TraceOptions {
  // Skip triangles whose geometric normal faces away from the ray (dot(ng, d) > 0): cull = back.
  bool cull_back_faces = false;
};

// A flat BVH node (pbrt-v4's LinearBVHNode): an interior node's first child follows it in the array
// and `offset` is its second child; a leaf's `offset` is its first triangle in leaf order.
struct LinearBVHNode {
  Vec3 bounds[2];                  // min, max
  std::uint32_t offset = 0;        // second child (interior) or first triangle (leaf)
  std::uint16_t triangle_count = 0;  // 0 = interior node
  std::uint8_t split_axis = 0;     // interior: visit the child on the ray's side of this axis first
  std::uint8_t padding = 0;
};
static_assert(sizeof(LinearBVHNode) == 32, "BVH nodes must stay 32 bytes: two per cache line");

// Four children side by side (struct of arrays), so that one 4-wide slab test checks all their boxes
// (Wald, Benthin, Boulos 2008, "Getting rid of packets"; Embree's BVH4). A slot is a leaf when its
// triangle_count > 0 (child = its first triangle in leaf order), an inner node when it is 0 (child =
// that node's index); unused slots hold an empty box (lower +∞, upper −∞), which no ray hits.
struct alignas(64) WideBVHNode {
  float lower[3][4];  // [axis][slot]
  float upper[3][4];
  std::uint32_t child[4];
  std::uint8_t triangle_count[4];
  std::uint8_t padding[12];
};
static_assert(sizeof(WideBVHNode) == 128, "wide nodes must stay two cache lines");

struct BvhStats {
  std::size_t nodes = 0;
  std::size_t leaves = 0;
  int max_depth = 0;
  std::size_t max_leaf_triangles = 0;
};

// Binned surface-area-heuristic BVH (Wald 2007, "On fast construction of SAH-based BVHs").
class Bvh {
 public:
  Bvh() = default;
  // Builds over `triangles` (copied, reordered into leaf order); threads as parallel_for takes them.
  explicit Bvh(std::span<const WorldTriangle> triangles, int threads = 0);

  // The nearest hit with t in (ray.t_min, ray.t_max); triangle ids index the span given to the build.
  TriangleHit intersect(const Ray& ray, TraceOptions options = {}) const;
  // Whether anything at all lies on the ray within (t_min, t_max), either facing: a shadow ray.
  bool occluded(const Ray& ray) const;

  // The binary tree as built (depth first), and the 4-wide tree the queries traverse.
  std::span<const LinearBVHNode> nodes() const { return nodes_; }
  std::span<const WideBVHNode> wide_nodes() const { return wide_; }
  BvhStats stats() const;
  std::size_t triangle_count() const { return triangles_.size(); }

 private:
  template <bool kNearestFirst, class Leaf>
  void traverse(const Ray& ray, float& t_max, Leaf&& leaf) const;
  std::uint32_t collapse(std::uint32_t binary_node);

  std::vector<LinearBVHNode> nodes_;
  std::vector<WideBVHNode> wide_;
  std::vector<WorldTriangle> triangles_;  // in leaf order
  std::vector<std::uint32_t> ids_;        // leaf order -> index in the original span
};

// Every triangle against every ray: slow, obviously right, the BVH's oracle in the tests.
class BruteForce {
 public:
  BruteForce() = default;
  explicit BruteForce(std::span<const WorldTriangle> triangles, int threads = 0);
  TriangleHit intersect(const Ray& ray, TraceOptions options = {}) const;
  bool occluded(const Ray& ray) const;

 private:
  std::vector<WorldTriangle> triangles_;
};

// What both accelerators offer; the tests hold them to the same answers.
template <class A>
concept TriangleAccelerator = requires(const A& a, const Ray& r, TraceOptions o) {
  { a.intersect(r, o) } -> std::same_as<TriangleHit>;
  { a.occluded(r) } -> std::same_as<bool>;
};
static_assert(TriangleAccelerator<Bvh> && TriangleAccelerator<BruteForce>);

// Whether the triangle faces away from a ray along `direction` (its CCW normal points along it).
inline bool is_back_facing(const WorldTriangle& tri, Vec3 direction) {
  return glm::dot(glm::cross(tri.p1 - tri.p0, tri.p2 - tri.p0), direction) > 0.0f;
}

}  // namespace shadelab
