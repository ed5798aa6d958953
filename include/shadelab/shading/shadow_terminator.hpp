// shadelab/shading/shadow_terminator.hpp — where a shadow test starts on a smooth low-poly surface.
//
// Owns: the point on the smooth surface that a triangle's vertex normals describe, for the shadow tests
// of both back ends (shadow rays and shadow-map lookups), and the rule for when a surface blocks a light
// by itself. Must not touch: the lighting models, visibility itself (the back ends decide that).
//
// Why: the shading normal is interpolated (smooth) but the triangle is flat, so near the terminator a
// facet hides the light from itself where the smooth surface it stands for would still be lit — whole
// facets drop to the ambient level (the "shadow terminator" artefact). The test starts instead on the
// smooth surface, and a light counts as blocked by the surface itself only where it lies behind both the
// facet's plane and the smooth tangent plane.
#pragma once

#include <array>

#include "shadelab/core/math.hpp"

namespace shadelab {

// Hanika, "Hacking the Shadow Terminator", Ray Tracing Gems II (2021), ch. 4: the hit point
// P = b0·p0 + b1·p1 + b2·p2 moved onto the tangent planes of the three vertices (normals n_i, unit, on
// the side the test leaves from), only where that moves it outward, and interpolated:
//   t_i = P − p_i,   d_i = min(t_i·n_i, 0),   t_i ← t_i − d_i·n_i   (P projected onto plane i, if below it)
//   P'  = Σ b_i·(p_i + t_i)  = P − Σ b_i·d_i·n_i
// P' = P at the vertices, on flat parts (every t_i·n_i = 0) and in concave parts (t_i·n_i > 0), so
// planes, creases and contact points keep their shadows; on convex parts it lies near the smooth surface.
inline Vec3 shadow_terminator_point(Vec3 b, const std::array<Vec3, 3>& p, const std::array<Vec3, 3>& n) {
  const Vec3 hit = b.x * p[0] + b.y * p[1] + b.z * p[2];
  Vec3 moved(0.0f);
  for (std::size_t i = 0; i < 3; ++i) {
    Vec3 to_hit = hit - p[i];
    const float below = glm::min(glm::dot(to_hit, n[i]), 0.0f);
    to_hit -= below * n[i];
    moved += b[static_cast<int>(i)] * (p[i] + to_hit);
  }
  return moved;
}

// Whether a surface blocks a light by itself: the direction to the light lies behind the facet's plane
// (geometric normal ng) and behind the smooth tangent plane (shading normal ns), both on the side the
// test leaves from. Behind one plane only is the terminator band: there the smooth surface still sees
// the light, and the shadow test from shadow_terminator_point decides.
inline bool behind_surface(Vec3 ng, Vec3 ns, Vec3 to_light) {
  return glm::dot(ng, to_light) < 0.0f && glm::dot(ns, to_light) <= 0.0f;
}

}  // namespace shadelab
