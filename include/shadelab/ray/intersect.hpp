// shadelab/ray/intersect.hpp — the two tests every traversal runs: ray–triangle and ray–box.
//
// Owns: the watertight ray–triangle test (Woop, Benthin, Wald 2013) and the slab test for boxes.
// Must not touch: shading, scenes, images — this is pure geometry, inlined into the hot loops
// (no allocation, no exceptions, no virtual calls).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "shadelab/core/math.hpp"
#include "shadelab/core/ray.hpp"

namespace shadelab {

// A ray prepared once for the watertight test: the axis kz of its largest direction component,
// the other two chosen so that the winding is preserved, and the shear that maps the direction to +z.
struct WatertightRay {
  Vec3 origin{0.0f};
  Vec3 direction{0.0f, 0.0f, -1.0f};
  int kx = 0, ky = 1, kz = 2;
  float sx = 0.0f, sy = 0.0f, sz = 1.0f;

  WatertightRay() = default;
  explicit WatertightRay(const Ray& ray) : origin(ray.origin), direction(ray.direction) {
    const Vec3 a = glm::abs(direction);
    kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    // Swapping keeps the sign of the edge functions tied to the triangle's winding.
    if (direction[kz] < 0.0f) std::swap(kx, ky);
    sx = direction[kx] / direction[kz];
    sy = direction[ky] / direction[kz];
    sz = 1.0f / direction[kz];
  }
};

// Barycentric coordinates (b0, b1, b2) of the hit, b0 + b1 + b2 = 1, and its parameter t.
struct TriangleIntersection {
  float t = std::numeric_limits<float>::infinity();
  Vec3 barycentric{0.0f};
};

// Watertight ray–triangle intersection (Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection",
// JCGT 2013): translate the vertices to the ray origin, shear so the ray runs along +z, then the 2D
// edge functions U = Cx·By − Cy·Bx, V = Ax·Cy − Ay·Cx, W = Bx·Ay − By·Ax decide inside-ness with the
// same arithmetic for an edge shared by two triangles, so a ray through an edge or a vertex always
// hits one of them. Exact zeros are recomputed in double (the paper's fallback). Both windings hit.
// Returns true for t in (t_min, t_max).
inline bool intersect_triangle(const WatertightRay& r, Vec3 p0, Vec3 p1, Vec3 p2, float t_min, float t_max,
                               TriangleIntersection& out) {
  const Vec3 a = p0 - r.origin, b = p1 - r.origin, c = p2 - r.origin;
  const float ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
  const float bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
  const float cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];

  // Edge functions, one per vertex (U weighs p0).
  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;
  if (u == 0.0f || v == 0.0f || w == 0.0f) {
    u = static_cast<float>(static_cast<double>(cx) * by - static_cast<double>(cy) * bx);
    v = static_cast<float>(static_cast<double>(ax) * cy - static_cast<double>(ay) * cx);
    w = static_cast<float>(static_cast<double>(bx) * ay - static_cast<double>(by) * ax);
  }
  // Inside when all three share a sign (either winding).
  if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
  const float det = u + v + w;
  if (det == 0.0f) return false;  // the ray lies in the triangle's plane

  // Scaled hit distance T = U·Az + V·Bz + W·Cz, t = T/det.
  const float t_scaled = u * (r.sz * a[r.kz]) + v * (r.sz * b[r.kz]) + w * (r.sz * c[r.kz]);
  const float t = t_scaled / det;
  if (!(t > t_min && t < t_max)) return false;
  const float inv_det = 1.0f / det;
  out.t = t;
  out.barycentric = Vec3(u * inv_det, v * inv_det, w * inv_det);
  return true;
}

// γ(n) = n·ε/(1 − n·ε) with ε = 2^-24: the bound on n rounded operations (pbrt, §6.8).
constexpr float rounding_gamma(int n) {
  constexpr float eps = std::numeric_limits<float>::epsilon() * 0.5f;
  return (static_cast<float>(n) * eps) / (1.0f - static_cast<float>(n) * eps);
}

// A ray prepared for the slab test: 1/d per axis and which slab plane comes first.
struct BoxRay {
  Vec3 origin{0.0f};
  Vec3 inv_direction{0.0f};
  int negative[3] = {0, 0, 0};

  explicit BoxRay(const Ray& ray) : origin(ray.origin), inv_direction(1.0f / ray.direction) {
    for (int k = 0; k < 3; ++k) negative[k] = inv_direction[k] < 0.0f ? 1 : 0;
  }
};

// Slab test (Kay & Kajiya 1986) for the box [lo, hi], hit when the ray's t-intervals per axis overlap
// within (t_min, t_max). The far distances grow by 1 + 2γ(3) so that rounding never misses a box
// that the exact ray touches (pbrt-v4, Bounds3::IntersectP) — the BVH stays as watertight as the
// triangle test. A ray lying in a slab's boundary plane gives 0·∞ = NaN there; the comparisons are
// written so that a NaN leaves the interval as it was (the ray counts as inside that slab).
inline bool intersect_box(const BoxRay& r, const Vec3 bounds[2], float t_min, float t_max) {
  constexpr float grow = 1.0f + 2.0f * rounding_gamma(3);
  float t0 = t_min, t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    const float near = (bounds[r.negative[k]][k] - r.origin[k]) * r.inv_direction[k];
    const float far = (bounds[1 - r.negative[k]][k] - r.origin[k]) * r.inv_direction[k] * grow;
    t0 = near > t0 ? near : t0;
    t1 = far < t1 ? far : t1;
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace shadelab
