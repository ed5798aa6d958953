// src/ray/bvh.cpp — building and traversing the BVH, and the brute-force oracle.
//
// Owns: the binned SAH build (parallel over subtrees near the root), flattening into depth-first
// LinearBVHNodes, their collapse into 4-wide nodes, and the stack traversal of those. Must not touch: shading, scenes, threads other than through
// parallel_for.
#include "shadelab/ray/bvh.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "shadelab/core/parallel.hpp"

namespace shadelab {
namespace {

constexpr int kBins = 16;
constexpr std::size_t kMaxLeafTriangles = 8;
// A subtree this large is worth building on its own thread.
constexpr std::size_t kParallelSubtree = 16384;
// A wide node pushes at most 3 more entries than it pops, and the wide tree is no deeper than the
// binary one (at most kMaxSahDepth + 32 levels): 4 per level is ample.
constexpr int kStackSize = 4 * 128;
// Below this depth SAH splits give way to median splits, which bound the rest of the tree's depth by
// log2(n) so that the traversal stack can never overflow.
constexpr int kMaxSahDepth = 64;

struct BuildTriangle {
  Bounds bounds;
  Vec3 centroid{0.0f};
  std::uint32_t index = 0;
};

float surface_area(const Bounds& b) {
  if (b.empty()) return 0.0f;
  const Vec3 d = b.extent();
  return 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
}

inline void extend(Bounds& a, const Bounds& b) {
  a.min = glm::min(a.min, b.min);
  a.max = glm::max(a.max, b.max);
}

// What a node's build needs to know about its triangles: their bounds and their centroids' bounds.
struct RangeBounds {
  Bounds bounds;
  Bounds centroids;
};

struct Builder {
  std::vector<BuildTriangle>& prims;
  int parallel_depth;  // subtrees above this depth split onto two threads

  RangeBounds measure(std::size_t begin, std::size_t end) const {
    RangeBounds r;
    for (std::size_t i = begin; i < end; ++i) {
      extend(r.bounds, prims[i].bounds);
      r.centroids.extend(prims[i].centroid);
    }
    return r;
  }

  // Reorders prims[begin, end) so that the first half (by centroid along `axis`) comes first.
  std::size_t median_split(std::size_t begin, std::size_t end, int axis) {
    const std::size_t mid = begin + (end - begin) / 2;
    auto first = prims.begin();
    std::nth_element(first + static_cast<std::ptrdiff_t>(begin), first + static_cast<std::ptrdiff_t>(mid),
                     first + static_cast<std::ptrdiff_t>(end), [axis](const BuildTriangle& a, const BuildTriangle& b) {
                       return a.centroid[axis] < b.centroid[axis] ||
                              (a.centroid[axis] == b.centroid[axis] && a.index < b.index);
                     });
    return mid;
  }

  // Appends the subtree over prims[begin, end) (whose bounds are `range`) to `nodes` depth-first: its
  // root is the node at the size `nodes` had on entry.
  void build(std::vector<LinearBVHNode>& nodes, std::size_t begin, std::size_t end, int depth, const RangeBounds& range) {
    const std::size_t me = nodes.size();
    nodes.push_back({});
    nodes[me].bounds[0] = range.bounds.min;
    nodes[me].bounds[1] = range.bounds.max;
    const std::size_t count = end - begin;
    auto make_leaf = [&] {
      nodes[me].offset = static_cast<std::uint32_t>(begin);
      nodes[me].triangle_count = static_cast<std::uint16_t>(count);
    };
    if (count <= 1) {
      make_leaf();
      return;
    }

    // Choose the split: SAH over kBins bins along the axis where the centroids spread most.
    const Bounds& centroids = range.centroids;
    const Vec3 spread = centroids.extent();
    const int axis = spread.x > spread.y ? (spread.x > spread.z ? 0 : 2) : (spread.y > spread.z ? 1 : 2);
    std::size_t mid = begin;
    RangeBounds left, right;
    bool children_measured = false;
    if (!(spread[axis] > 0.0f) || depth >= kMaxSahDepth) {
      // All centroids coincide (no plane separates them) or the tree is already deep: a leaf, or an
      // even split by position along the axis if a leaf would be too big.
      if (count <= kMaxLeafTriangles) {
        make_leaf();
        return;
      }
      mid = median_split(begin, end, axis);
    } else {
      const float bin_scale = kBins / spread[axis];
      auto bin_of = [&](const BuildTriangle& p) {
        const int b = static_cast<int>(bin_scale * (p.centroid[axis] - centroids.min[axis]));
        return std::clamp(b, 0, kBins - 1);
      };
      std::array<RangeBounds, kBins> bins{};
      std::array<std::size_t, kBins> bin_count{};
      for (std::size_t i = begin; i < end; ++i) {
        const int b = bin_of(prims[i]);
        ++bin_count[b];
        extend(bins[b].bounds, prims[i].bounds);
        bins[b].centroids.extend(prims[i].centroid);
      }
      // cost(split after bin s) = 1/2 + (N_L·A_L + N_R·A_R) / A  (a box test costs half a triangle test)
      std::array<float, kBins - 1> cost{};
      Bounds below;
      std::size_t below_count = 0;
      for (int s = 0; s < kBins - 1; ++s) {
        extend(below, bins[s].bounds);
        below_count += bin_count[s];
        cost[s] = static_cast<float>(below_count) * surface_area(below);
      }
      Bounds above;
      std::size_t above_count = 0;
      for (int s = kBins - 1; s >= 1; --s) {
        extend(above, bins[s].bounds);
        above_count += bin_count[s];
        cost[s - 1] += static_cast<float>(above_count) * surface_area(above);
      }
      int best = -1;
      float best_cost = std::numeric_limits<float>::infinity();
      std::size_t left_count = 0;
      for (int s = 0; s < kBins - 1; ++s) {
        left_count += bin_count[s];
        if (left_count == 0 || left_count == count) continue;
        if (cost[s] < best_cost) {
          best_cost = cost[s];
          best = s;
        }
      }
      const float area = surface_area(range.bounds);
      best_cost = 0.5f + (area > 0.0f ? best_cost / area : 0.0f);
      const float leaf_cost = static_cast<float>(count);
      if (best < 0 || (count <= kMaxLeafTriangles && leaf_cost <= best_cost)) {
        if (count <= kMaxLeafTriangles) {
          make_leaf();
          return;
        }
        mid = median_split(begin, end, axis);
      } else {
        const auto split = std::partition(prims.begin() + static_cast<std::ptrdiff_t>(begin),
                                          prims.begin() + static_cast<std::ptrdiff_t>(end),
                                          [&](const BuildTriangle& p) { return bin_of(p) <= best; });
        mid = static_cast<std::size_t>(split - prims.begin());
        // The children's bounds are the unions of their bins': no second pass over the triangles.
        for (int b = 0; b < kBins; ++b) {
          RangeBounds& side = b <= best ? left : right;
          extend(side.bounds, bins[b].bounds);
          extend(side.centroids, bins[b].centroids);
        }
        children_measured = true;
      }
    }
    if (!children_measured) {
      left = measure(begin, mid);
      right = measure(mid, end);
    }
    nodes[me].split_axis = static_cast<std::uint8_t>(axis);

    // The children: the first follows `me`, the second's index goes into `offset`.
    if (depth < parallel_depth && count >= kParallelSubtree) {
      std::vector<LinearBVHNode> halves[2];
      parallel_for(2, 2, [&](std::size_t h) {
        halves[h].reserve(2 * (h == 0 ? mid - begin : end - mid));
        if (h == 0) build(halves[0], begin, mid, depth + 1, left);
        else build(halves[1], mid, end, depth + 1, right);
      });
      nodes.reserve(nodes.size() + halves[0].size() + halves[1].size());
      for (auto& half : halves) {
        const auto base = static_cast<std::uint32_t>(nodes.size());
        if (&half == &halves[1]) nodes[me].offset = base;
        for (LinearBVHNode n : half) {
          if (n.triangle_count == 0) n.offset += base;  // interior offsets were relative to the half
          nodes.push_back(n);
        }
      }
    } else {
      build(nodes, begin, mid, depth + 1, left);
      nodes[me].offset = static_cast<std::uint32_t>(nodes.size());
      build(nodes, mid, end, depth + 1, right);
    }
  }
};

}  // namespace

Bvh::Bvh(std::span<const WorldTriangle> triangles, int threads) {
  std::vector<BuildTriangle> prims(triangles.size());
  parallel_for((triangles.size() + 4095) / 4096, threads, [&](std::size_t chunk) {
    const std::size_t end = std::min(triangles.size(), (chunk + 1) * 4096);
    for (std::size_t i = chunk * 4096; i < end; ++i) {
      BuildTriangle& p = prims[i];
      p.bounds.extend(triangles[i].p0);
      p.bounds.extend(triangles[i].p1);
      p.bounds.extend(triangles[i].p2);
      p.centroid = p.bounds.center();
      p.index = static_cast<std::uint32_t>(i);
    }
  });
  if (prims.empty()) return;
  int parallel_depth = 0;
  for (int t = resolve_threads(threads); t > 1; t /= 2) ++parallel_depth;
  Builder builder{prims, parallel_depth};
  nodes_.reserve(2 * prims.size());
  builder.build(nodes_, 0, prims.size(), 0, builder.measure(0, prims.size()));

  triangles_.resize(prims.size());
  ids_.resize(prims.size());
  for (std::size_t i = 0; i < prims.size(); ++i) {
    triangles_[i] = triangles[prims[i].index];
    ids_[i] = prims[i].index;
  }
  wide_.reserve(nodes_.size() / 2 + 1);
  collapse(0);
}

namespace {

float box_area(const LinearBVHNode& n) {
  const Vec3 d = n.bounds[1] - n.bounds[0];
  return 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
}

// The ray as the 4-wide slab test reads it: origin, 1/d and which plane comes first, per axis.
struct WideBoxRay {
  float origin[3], inv_direction[3];
  int negative[3];
  explicit WideBoxRay(const BoxRay& r) {
    for (int k = 0; k < 3; ++k) {
      origin[k] = r.origin[k];
      inv_direction[k] = r.inv_direction[k];
      negative[k] = r.negative[k];
    }
  }
};

// intersect_box (intersect.hpp) on the four slots of `node` at once, with the very same operations
// in the same order, so a slot is hit exactly when the scalar test would hit its box. Returns a bit
// per hit slot and each slot's entry distance in t_enter.
inline unsigned intersect_boxes(const WideBoxRay& r, const WideBVHNode& node, float t_min, float t_max, float t_enter[4]) {
  constexpr float grow = 1.0f + 2.0f * rounding_gamma(3);
#if defined(__SSE2__)
  __m128 t0 = _mm_set1_ps(t_min), t1 = _mm_set1_ps(t_max);
  for (int k = 0; k < 3; ++k) {
    const __m128 lower = _mm_load_ps(node.lower[k]), upper = _mm_load_ps(node.upper[k]);
    const __m128 o = _mm_set1_ps(r.origin[k]), inv = _mm_set1_ps(r.inv_direction[k]);
    const __m128 near = _mm_mul_ps(_mm_sub_ps(r.negative[k] ? upper : lower, o), inv);
    const __m128 far = _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(r.negative[k] ? lower : upper, o), inv), _mm_set1_ps(grow));
    t0 = _mm_max_ps(near, t0);  // near > t0 ? near : t0 (a NaN leaves t0)
    t1 = _mm_min_ps(far, t1);   // far < t1 ? far : t1
  }
  _mm_storeu_ps(t_enter, t0);
  return static_cast<unsigned>(_mm_movemask_ps(_mm_cmple_ps(t0, t1)));
#else
  unsigned hits = 0;
  for (int i = 0; i < 4; ++i) {
    float t0 = t_min, t1 = t_max;
    for (int k = 0; k < 3; ++k) {
      const float near = ((r.negative[k] ? node.upper : node.lower)[k][i] - r.origin[k]) * r.inv_direction[k];
      const float far = ((r.negative[k] ? node.lower : node.upper)[k][i] - r.origin[k]) * r.inv_direction[k] * grow;
      t0 = near > t0 ? near : t0;
      t1 = far < t1 ? far : t1;
    }
    t_enter[i] = t0;
    if (t0 <= t1) hits |= 1u << i;
  }
  return hits;
#endif
}

}  // namespace

// Collapses the binary subtree at `binary_node` into wide nodes (Embree's BVH4 from a BVH2): the node's
// children become slots, and while a slot is free the inner child with the largest surface area is
// replaced by its two children. Returns the wide node's index.
std::uint32_t Bvh::collapse(std::uint32_t binary_node) {
  const auto me = static_cast<std::uint32_t>(wide_.size());
  wide_.emplace_back();
  std::array<std::uint32_t, 4> slots{};
  int used = 0;
  const LinearBVHNode& root = nodes_[binary_node];
  if (root.triangle_count > 0) {
    slots[used++] = binary_node;  // a whole tree that is one leaf
  } else {
    slots[used++] = binary_node + 1;
    slots[used++] = root.offset;
  }
  while (used < 4) {
    int widest = -1;
    for (int i = 0; i < used; ++i)
      if (nodes_[slots[i]].triangle_count == 0 && (widest < 0 || box_area(nodes_[slots[i]]) > box_area(nodes_[slots[widest]])))
        widest = i;
    if (widest < 0) break;
    const std::uint32_t opened = slots[widest];
    slots[widest] = opened + 1;
    slots[used++] = nodes_[opened].offset;
  }
  std::array<std::uint32_t, 4> child{};
  for (int i = 0; i < used; ++i) {
    const LinearBVHNode& n = nodes_[slots[i]];
    child[i] = n.triangle_count > 0 ? n.offset : collapse(slots[i]);  // (may grow wide_: index it afresh)
  }
  WideBVHNode& w = wide_[me];
  for (int i = 0; i < 4; ++i) {
    const bool filled = i < used;
    for (int k = 0; k < 3; ++k) {
      w.lower[k][i] = filled ? nodes_[slots[i]].bounds[0][k] : std::numeric_limits<float>::infinity();
      w.upper[k][i] = filled ? nodes_[slots[i]].bounds[1][k] : -std::numeric_limits<float>::infinity();
    }
    w.child[i] = filled ? child[i] : 0;
    w.triangle_count[i] = filled ? static_cast<std::uint8_t>(nodes_[slots[i]].triangle_count) : 0;
  }
  return me;
}

// Traversal of the wide tree with an explicit stack. Each node's four boxes are tested at once and
// the hit slots (inner nodes and leaves alike) are pushed with their entry distance; an entry that
// lies beyond the shrunken t_max when it is popped is skipped. With kNearestFirst (nearest-hit
// queries) the slots are pushed farthest first, so the nearest is visited next and the far ones are
// often culled; shadow rays skip the sort, since any hit ends them.
// `leaf(i, t_max)` tests triangle i and may shrink t_max; it returns true to end the traversal.
template <bool kNearestFirst, class Leaf>
void Bvh::traverse(const Ray& ray, float& t_max, Leaf&& leaf) const {
  if (wide_.empty()) return;
  const WideBoxRay box_ray{BoxRay(ray)};
  struct Entry {
    std::uint32_t child;           // a wide node, or a leaf's first triangle
    std::uint32_t triangle_count;  // 0 for a wide node
    float t_enter;
  };
  Entry stack[kStackSize];
  int top = 0;
  stack[top++] = {0, 0, ray.t_min};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.t_enter > t_max) continue;
    if (entry.triangle_count > 0) {
      for (std::uint32_t t = entry.child; t < entry.child + entry.triangle_count; ++t)
        if (leaf(t, t_max)) return;
      continue;
    }
    const WideBVHNode& node = wide_[entry.child];
    float t_enter[4];
    unsigned hits = intersect_boxes(box_ray, node, ray.t_min, t_max, t_enter);
    const int first = top;
    while (hits != 0) {
      const int i = std::countr_zero(hits);
      hits &= hits - 1;
      stack[top++] = {node.child[i], node.triangle_count[i], t_enter[i]};
    }
    if constexpr (kNearestFirst) {  // farthest deepest: insertion sort by decreasing entry distance
      for (int a = first + 1; a < top; ++a)
        for (int b = a; b > first && stack[b].t_enter > stack[b - 1].t_enter; --b) std::swap(stack[b], stack[b - 1]);
    }
  }
}

// A tie (two triangles at exactly the same t: a ray through their shared edge) goes to the lower
// triangle id, as in brute force, so that the answer never depends on the order of the traversal.
TriangleHit Bvh::intersect(const Ray& ray, TraceOptions options) const {
  TriangleHit hit;
  const WatertightRay tri_ray(ray);
  float t_max = ray.t_max;
  traverse<true>(ray, t_max, [&](std::uint32_t i, float& t) {
    const WorldTriangle& tri = triangles_[i];
    TriangleIntersection x;
    const float t_limit = hit.found() ? std::nextafter(t, std::numeric_limits<float>::infinity()) : t;
    if (!intersect_triangle(tri_ray, tri.p0, tri.p1, tri.p2, ray.t_min, t_limit, x)) return false;
    if (x.t == t && ids_[i] > hit.triangle) return false;
    if (options.cull_back_faces && is_back_facing(tri, ray.direction)) return false;
    t = x.t;
    hit.t = x.t;
    hit.barycentric = x.barycentric;
    hit.triangle = ids_[i];
    return false;
  });
  return hit;
}

bool Bvh::occluded(const Ray& ray) const {
  const WatertightRay tri_ray(ray);
  float t_max = ray.t_max;
  bool blocked = false;
  traverse<false>(ray, t_max, [&](std::uint32_t i, float& t) {
    const WorldTriangle& tri = triangles_[i];
    TriangleIntersection x;
    blocked = intersect_triangle(tri_ray, tri.p0, tri.p1, tri.p2, ray.t_min, t, x);
    return blocked;  // any hit will do
  });
  return blocked;
}

BvhStats Bvh::stats() const {
  BvhStats s;
  s.nodes = nodes_.size();
  if (nodes_.empty()) return s;
  std::vector<std::pair<std::uint32_t, int>> todo{{0u, 1}};
  while (!todo.empty()) {
    const auto [n, depth] = todo.back();
    todo.pop_back();
    s.max_depth = std::max(s.max_depth, depth);
    if (nodes_[n].triangle_count > 0) {
      ++s.leaves;
      s.max_leaf_triangles = std::max<std::size_t>(s.max_leaf_triangles, nodes_[n].triangle_count);
    } else {
      todo.push_back({n + 1, depth + 1});
      todo.push_back({nodes_[n].offset, depth + 1});
    }
  }
  return s;
}

BruteForce::BruteForce(std::span<const WorldTriangle> triangles, int /*threads*/)
    : triangles_(triangles.begin(), triangles.end()) {}

TriangleHit BruteForce::intersect(const Ray& ray, TraceOptions options) const {
  TriangleHit hit;
  const WatertightRay tri_ray(ray);
  float t_max = ray.t_max;
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    const WorldTriangle& tri = triangles_[i];
    TriangleIntersection x;
    if (!intersect_triangle(tri_ray, tri.p0, tri.p1, tri.p2, ray.t_min, t_max, x)) continue;
    if (options.cull_back_faces && is_back_facing(tri, ray.direction)) continue;
    t_max = x.t;
    hit = {static_cast<std::uint32_t>(i), x.t, x.barycentric};
  }
  return hit;
}

bool BruteForce::occluded(const Ray& ray) const {
  const WatertightRay tri_ray(ray);
  for (const WorldTriangle& tri : triangles_) {
    TriangleIntersection x;
    if (intersect_triangle(tri_ray, tri.p0, tri.p1, tri.p2, ray.t_min, ray.t_max, x)) return true;
  }
  return false;
}

}  // namespace shadelab
