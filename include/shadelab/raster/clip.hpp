// shadelab/raster/clip.hpp — clipping in homogeneous clip space, before the perspective divide.
//
// Owns: the clip planes, outcodes (trivial reject and "which planes does this triangle cross"), the
// fixed-capacity polygon and the one Sutherland–Hodgman helper clip_against(plane).
//
// A point (x, y, z, w) is inside the view volume when −w ≤ x, y, z ≤ w. The near and far planes are
// clipped exactly, so nothing behind the eye ever reaches the divide (no wrap-around). Left, right,
// bottom and top use a guard band instead: a triangle is clipped against |x|, |y| ≤ G·w only, G = 32,
// which keeps snapped fixed-point window coordinates far from overflow while leaving almost every
// triangle that pokes out of the screen unclipped (the scissor to the screen happens in setup).
#pragma once

#include <array>
#include <cstdint>

#include "shadelab/core/math.hpp"
#include "shadelab/raster/shader.hpp"

namespace shadelab {

inline constexpr float kGuardBand = 32.0f;

// A vertex in clip space with the varyings the vertex stage wrote for it.
template <int N>
struct ClipVertex {
  Vec4 position{0.0f};
  Varyings<N> varyings;
};

// The planes as 4-vectors p with inside ⇔ p·(x, y, z, w) ≥ 0. Bits 0–5 are the frustum (trivial
// reject); bits 6–9 the guard band (clipping, with near and far).
enum ClipPlane : int { kLeft, kRight, kBottom, kTop, kNear, kFar, kGuardLeft, kGuardRight, kGuardBottom, kGuardTop };
inline constexpr int kClipPlaneCount = 10;
inline constexpr std::uint32_t kFrustumBits = 0x3Fu;
inline constexpr std::uint32_t kClippingBits = (1u << kNear) | (1u << kFar) | (0xFu << kGuardLeft);

inline Vec4 clip_plane(int plane) {
  constexpr float g = kGuardBand;
  static constexpr std::array<Vec4, kClipPlaneCount> planes{
      Vec4(1, 0, 0, 1),  Vec4(-1, 0, 0, 1), Vec4(0, 1, 0, 1),  Vec4(0, -1, 0, 1),  Vec4(0, 0, 1, 1),
      Vec4(0, 0, -1, 1), Vec4(1, 0, 0, g),  Vec4(-1, 0, 0, g), Vec4(0, 1, 0, g),   Vec4(0, -1, 0, g)};
  return planes[static_cast<std::size_t>(plane)];
}

// Bit i set ⇔ the point is outside plane i.
inline std::uint32_t outcode(Vec4 p) {
  std::uint32_t code = 0;
  for (int i = 0; i < kClipPlaneCount; ++i)
    if (glm::dot(clip_plane(i), p) < 0.0f) code |= 1u << i;
  return code;
}

struct TriangleOutcodes {
  std::uint32_t all = 0;  // AND of the vertices' codes: outside one plane together
  std::uint32_t any = 0;  // OR: the planes the triangle crosses

  // Entirely outside one frustum plane: nothing of it can be seen.
  bool trivially_rejected() const { return (all & kFrustumBits) != 0; }
  // The planes that must actually be clipped against.
  std::uint32_t planes_to_clip() const { return any & kClippingBits; }
};

// The triangle's codes from its vertices' codes (the vertex stage computes those once per vertex).
inline TriangleOutcodes combine_outcodes(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  return TriangleOutcodes{a & b & c, a | b | c};
}

inline TriangleOutcodes classify(const std::array<Vec4, 3>& p) {
  return combine_outcodes(outcode(p[0]), outcode(p[1]), outcode(p[2]));
}

// A convex polygon: each clipping plane adds at most one vertex (rounding may bend that rule; a vertex
// beyond the capacity is dropped rather than written out of bounds).
template <int N>
struct ClipPolygon {
  static constexpr int kCapacity = 3 + 6 + 3;  // 3 + one per clipping plane, and slack for rounding
  std::array<ClipVertex<N>, kCapacity> vertex;
  int size = 0;

  void push(const ClipVertex<N>& v) {
    if (size < kCapacity) vertex[static_cast<std::size_t>(size++)] = v;
  }
  const ClipVertex<N>& operator[](int i) const { return vertex[static_cast<std::size_t>(i)]; }
};

// The point where edge (inside, outside) meets the plane: v = a + t(b − a), t = d_a / (d_a − d_b), with
// varyings linear in clip space like the position. Always measured from the inside vertex, so the two
// triangles sharing an edge compute the same point and stay watertight after clipping.
template <int N>
ClipVertex<N> edge_intersection(const ClipVertex<N>& inside, float d_inside, const ClipVertex<N>& outside,
                                float d_outside) {
  const float t = d_inside / (d_inside - d_outside);
  ClipVertex<N> v;
  v.position = inside.position + t * (outside.position - inside.position);
  for (int i = 0; i < N; ++i) v.varyings[i] = inside.varyings[i] + t * (outside.varyings[i] - inside.varyings[i]);
  return v;
}

// Sutherland–Hodgman against one plane: keeps the part of `in` with plane·p ≥ 0.
template <int N>
void clip_against(const ClipPolygon<N>& in, Vec4 plane, ClipPolygon<N>& out) {
  out.size = 0;
  if (in.size == 0) return;
  const ClipVertex<N>* previous = &in[in.size - 1];
  float d_previous = glm::dot(plane, previous->position);
  for (int i = 0; i < in.size; ++i) {
    const ClipVertex<N>& current = in[i];
    const float d_current = glm::dot(plane, current.position);
    // A vertex on the plane counts as inside and is kept as it is, never duplicated.
    if ((d_previous > 0.0f && d_current < 0.0f) || (d_previous < 0.0f && d_current > 0.0f)) {
      out.push(d_previous >= 0.0f ? edge_intersection(*previous, d_previous, current, d_current)
                                  : edge_intersection(current, d_current, *previous, d_previous));
    }
    if (d_current >= 0.0f) out.push(current);
    previous = &current;
    d_previous = d_current;
  }
}

// The triangle clipped against every plane in `planes` (a mask of ClipPlane bits), as a convex polygon
// whose vertices keep the triangle's winding. An empty polygon when nothing is left.
template <int N>
ClipPolygon<N> clip_triangle(const std::array<ClipVertex<N>, 3>& triangle, std::uint32_t planes) {
  std::array<ClipPolygon<N>, 2> buffers;
  int current = 0;
  for (const ClipVertex<N>& v : triangle) buffers[0].push(v);
  for (int plane = 0; plane < kClipPlaneCount && buffers[current].size > 0; ++plane) {
    if (!(planes & (1u << plane))) continue;
    clip_against(buffers[current], clip_plane(plane), buffers[1 - current]);
    current = 1 - current;
  }
  return buffers[current];
}

}  // namespace shadelab
