// shadelab/ray/visibility.hpp — the one visibility predicate of the ray back ends (pbrt's Unoccluded):
// where a hit's shadow rays start, and whether a light or a point is seen from there. The ray caster's
// shadows and the path tracer's next-event estimation both ask it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "shadelab/ray/world.hpp"
#include "shadelab/shading/lighting.hpp"

namespace shadelab {

// Where a hit's shadow rays start (shading/shadow_terminator.hpp): `point` on the smooth surface of the
// vertex normals (Hanika 2021), with the geometric and the smooth normal, both on the side the rays leave.
// `triangle` is the hit's own triangle (kNoTriangle for a flat origin): from a point above it, a ray into
// the terminator band crosses the facet's plane, and where it crosses inside the facet that is the facet
// the smooth surface stands for, not an occluder.
struct ShadowOrigin {
  Vec3 point{0.0f};
  Vec3 geometric_normal{0.0f, 1.0f, 0.0f};
  Vec3 smooth_normal{0.0f, 1.0f, 0.0f};
  std::uint32_t triangle = kNoTriangle;
};
// The origin at barycentrics b of triangle t, leaving on the side of `side_normal` (its geometric normal,
// either orientation): the vertex normals turned to that side and shadow_terminator_point.
ShadowOrigin smooth_shadow_origin(const WorldGeometry& world, std::size_t t, Vec3 b, Vec3 side_normal);
// A flat surface's origin: p itself, both normals ng (flat shading lights with the face normal).
inline ShadowOrigin flat_shadow_origin(Vec3 p, Vec3 ng) { return ShadowOrigin{p, ng, ng}; }

// Whether the light is unoccluded from `origin`: a shadow ray from its point, offset off the surface
// along its geometric normal (`magnitude`: hit_magnitude of the hit), to the light's position, or to
// infinity for a directional light. A light behind both the facet's plane and the smooth tangent plane
// is blocked by the surface itself (behind_surface); behind the facet's plane only (the terminator band)
// the ray decides, passing through the origin's own triangle.
bool unoccluded(const WorldGeometry& world, const ShadowOrigin& origin, float magnitude, const ShadingLight& light);
// Whether point q of a surface (geometric normal ng_q, hit_magnitude magnitude_q) is unoccluded from
// `origin`: the segment between both points, each end offset off its own surface toward the other.
bool unoccluded(const WorldGeometry& world, const ShadowOrigin& origin, float magnitude, Vec3 q, Vec3 ng_q,
                float magnitude_q);

// The shadow rays of one hit point p, light by light from `origin`: visibility[i] = 0 where lights[i] is
// occluded (unoccluded() above), 1 elsewhere. A light that adds nothing at p anyway — att·spot = 0, or
// behind `facing` (the lit side's shading normal) when given — casts no ray and stays 1. Returns the
// number of shadow rays cast. `visibility` has lights.size() entries.
std::size_t light_visibility(const WorldGeometry& world, const ShadowOrigin& origin, float magnitude, Vec3 p,
                             const Vec3* facing, std::span<const ShadingLight> lights, std::span<float> visibility);

}  // namespace shadelab
