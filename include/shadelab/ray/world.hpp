// shadelab/ray/world.hpp — every triangle of every object, in world space, ready to trace.
//
// Owns: flattening a Scene's objects (mesh × model matrix) into one world-space triangle list with
// per-vertex world normals and per-triangle material and normals, plus the accelerator over it. Must not
// touch: the Scene itself (read only) or shading.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/ray/accelerator.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/shading/surface.hpp"

namespace shadelab {

struct WorldGeometry {
  // Per vertex (objects' vertices appended in object order).
  std::vector<Vec3> positions;  // model matrix applied
  std::vector<Vec3> normals;    // normal matrix applied, renormalised
  // Per triangle.
  std::vector<std::uint32_t> indices;            // three per triangle, into positions
  std::vector<std::uint32_t> triangle_material;  // index into Scene::materials
  std::vector<std::uint32_t> triangle_object;    // index into Scene::objects
  // The unit normal of the world-space winding: it decides facing, so a mirrored object's triangles
  // (negative determinant) turn into back faces exactly as their clockwise screen winding does in the
  // rasterizer. Zero for a degenerate triangle.
  std::vector<Vec3> geometric_normals;
  // The model-space face normal through the normal matrix: the flat-shading normal. Equal to the
  // geometric normal except on mirrored objects, where it keeps pointing outward like the vertex normals.
  std::vector<Vec3> flat_normals;
  // Per vertex for texturing, each empty when no object needs it: uvs where any mesh has them (0 on the
  // others), vertex colours where any mesh has them (1 on the others), world tangents (M·T, handedness
  // w·sign det M) where a material has a normal map (from the mesh, or compute_tangents).
  std::vector<Vec2> uvs;
  std::vector<Vec3> colors;
  std::vector<Vec4> tangents;
  SceneAccelerator accelerator;  // Embree or the BVH, over the triangles in this order (its ids index the arrays above)
  float scale = 1.0f;  // the largest absolute world coordinate (at least 1e-3): for ray offsets

  std::size_t triangle_count() const { return triangle_material.size(); }
  std::uint32_t vertex(std::size_t t, int k) const { return indices[3 * t + static_cast<std::size_t>(k)]; }
  // The interpolated world position b0·p0 + b1·p1 + b2·p2.
  Vec3 position_at(std::size_t t, Vec3 b) const {
    return b.x * positions[vertex(t, 0)] + b.y * positions[vertex(t, 1)] + b.z * positions[vertex(t, 2)];
  }
  Vec2 uv(std::size_t t, int k) const { return uvs.empty() ? Vec2(0.0f) : uvs[vertex(t, k)]; }
  Vec2 uv_at(std::size_t t, Vec3 b) const { return b.x * uv(t, 0) + b.y * uv(t, 1) + b.z * uv(t, 2); }
  Vec3 color(std::size_t t, int k) const { return colors.empty() ? Vec3(1.0f) : colors[vertex(t, k)]; }
  Vec3 color_at(std::size_t t, Vec3 b) const { return b.x * color(t, 0) + b.y * color(t, 1) + b.z * color(t, 2); }
  Vec4 tangent_at(std::size_t t, Vec3 b) const {
    if (tangents.empty()) return Vec4(0.0f);
    return b.x * tangents[vertex(t, 0)] + b.y * tangents[vertex(t, 1)] + b.z * tangents[vertex(t, 2)];
  }
  // The interpolated vertex normal, renormalised (Phong shading's normal).
  Vec3 normal_at(std::size_t t, Vec3 b) const;
  // The triangle's area, ½|e1 × e2|.
  float area(std::size_t t) const;
};

// What the texture lookups need at barycentrics b of triangle t: uv, the uv frame ∂P/∂u, ∂P/∂v, the
// tangent and the vertex colour (the footprint is the caller's: it depends on the ray).
SurfaceAttributes surface_attributes(const WorldGeometry& world, std::size_t t, Vec3 b);

// Transforms every object to world space and builds the accelerator (on `threads` threads, 0 = all).
WorldGeometry build_world_geometry(const Scene& scene, int threads = 0, Accelerator accelerator = Accelerator::automatic);

// A point just off a surface, for a ray leaving it toward `direction`: offset along the geometric
// normal ng to the side the ray leaves on, by a distance proportional to the magnitude of the
// coordinates (the rounding error of the hit point grows with them) — no acne, and far too small to
// leak through any real gap.
Vec3 offset_ray_origin(Vec3 p, Vec3 ng, Vec3 direction, float magnitude);

// The magnitude a hit's offset is scaled by: the largest coordinate of the hit and its triangle.
float hit_magnitude(const WorldGeometry& world, std::size_t t, Vec3 p);

}  // namespace shadelab
