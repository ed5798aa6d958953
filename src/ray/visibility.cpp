// src/ray/visibility.cpp — shadow-ray origins and the visibility predicate (ray/visibility.hpp).
//
// Owns: where a shadow ray starts and whether it arrives. Must not touch: what a visible light adds
// (the ray caster's shade() calls, the path tracer's estimators).
#include "shadelab/ray/visibility.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "shadelab/shading/shadow_terminator.hpp"

namespace shadelab {

ShadowOrigin smooth_shadow_origin(const WorldGeometry& world, std::size_t t, Vec3 b, Vec3 side_normal) {
  const Vec3 smooth = world.normal_at(t, b);
  const float side = glm::dot(smooth, side_normal) >= 0.0f ? 1.0f : -1.0f;  // mirrored objects, back faces
  std::array<Vec3, 3> positions, normals;
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t v = world.vertex(t, k);
    positions[static_cast<std::size_t>(k)] = world.positions[v];
    normals[static_cast<std::size_t>(k)] = side * world.normals[v];
  }
  return ShadowOrigin{shadow_terminator_point(b, positions, normals), side_normal, side * smooth,
                      static_cast<std::uint32_t>(t)};
}

bool unoccluded(const WorldGeometry& world, const ShadowOrigin& origin, float magnitude, const ShadingLight& light) {
  const Vec3 p = origin.point, ng = origin.geometric_normal;
  const Vec3 to_light = light.position.w == 0.0f ? Vec3(light.position) : Vec3(light.position) - p;
  // A light behind the surface, seen from this side, is blocked by the surface itself: an opaque
  // wall shadows its far side (without this, the offset would push the origin through the wall).
  if (behind_surface(ng, origin.smooth_normal, to_light)) return false;
  Ray shadow;
  shadow.origin = offset_ray_origin(p, ng, ng, magnitude);
  if (light.position.w == 0.0f) {
    shadow.direction = to_light;
  } else {
    const Vec3 d = Vec3(light.position) - shadow.origin;
    const float distance = glm::length(d);
    if (!(distance > 0.0f)) return true;
    shadow.direction = d / distance;
    shadow.t_max = distance;
  }
  if (origin.triangle != kNoTriangle && glm::dot(ng, shadow.direction) < 0.0f) {
    // Into the terminator band: the ray meets the facet's own plane once; past the facet itself, go on.
    const TriangleHit first = world.accelerator.intersect(shadow);
    if (!first.found()) return true;
    if (first.triangle != origin.triangle) return false;
    shadow.t_min = std::nextafter(first.t, std::numeric_limits<float>::infinity());
  }
  return !world.accelerator.occluded(shadow);
}

bool unoccluded(const WorldGeometry& world, const ShadowOrigin& origin, float magnitude, Vec3 q, Vec3 ng_q,
                float magnitude_q) {
  const Vec3 p = origin.point;
  const Vec3 o = offset_ray_origin(p, origin.geometric_normal, q - p, magnitude);
  const Vec3 e = offset_ray_origin(q, ng_q, p - q, magnitude_q);
  const Vec3 d = e - o;
  const float distance = glm::length(d);
  if (!(distance > 0.0f)) return true;
  return !world.accelerator.occluded(Ray{o, d / distance, 0.0f, distance});
}

std::size_t light_visibility(const WorldGeometry& world, const ShadowOrigin& origin, float magnitude, Vec3 p,
                             const Vec3* facing, std::span<const ShadingLight> lights, std::span<float> visibility) {
  std::size_t rays = 0;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    visibility[i] = 1.0f;
    const LightIncidence in = light_incidence(lights[i], p);
    if (in.scale == 0.0f) continue;
    if (facing && glm::dot(*facing, in.to_light) <= 0.0f) continue;
    ++rays;
    if (!unoccluded(world, origin, magnitude, lights[i])) visibility[i] = 0.0f;
  }
  return rays;
}

}  // namespace shadelab
