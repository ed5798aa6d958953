// shadelab/scene/mesh.hpp — indexed triangle meshes (structure of arrays).
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/core/math.hpp"

namespace shadelab {

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;    // one unit normal per position (empty until computed)
  std::vector<Vec2> uvs;        // empty, or one per position
  std::vector<Vec3> colors;     // empty, or one linear RGB vertex colour per position (glTF COLOR_0, PLY, OBJ)
  // Empty, or one per position: xyz the unit tangent along +u, w = ±1 the handedness, so that the
  // bitangent (along +v) is w·(N × T) — MikkTSpace's convention (glTF TANGENT). compute_tangents fills it.
  std::vector<Vec4> tangents;
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise = front

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Area-weighted smooth vertex normals: each vertex gets the normalised sum of the cross products
// (un-normalised face normals, |e1 × e2| = 2·area) of the triangles around it.
void compute_smooth_normals(Mesh& mesh);

// Smooth normals that keep hard edges: each triangle corner gets the area-weighted sum of the faces
// around its position (vertices at equal positions count as one) whose unit normals are within
// `crease_degrees` of its own face's; a vertex whose corners end up with different normals is split,
// so a cube gets 24 vertices (3 normals per corner) and a fine sphere stays smooth. Where `keep` is
// non-empty, vertices with keep[v] true keep their normal and are not split (a file's own normals).
void compute_crease_normals(Mesh& mesh, float crease_degrees = 60.0f, const std::vector<bool>& keep = {});

// ∂P/∂u and ∂P/∂v of a triangle, from its uv Jacobian: e1 = Pu·Δu1 + Pv·Δv1, e2 = Pu·Δu2 + Pv·Δv2, so
// Pu = (e1·Δv2 − e2·Δv1)/det and Pv = (e2·Δu1 − e1·Δu2)/det with det = Δu1·Δv2 − Δu2·Δv1 (zero, and
// `valid` false, for a triangle whose uvs are degenerate).
struct UvFrame {
  Vec3 dp_du{0.0f};
  Vec3 dp_dv{0.0f};
  bool valid = false;
};
inline UvFrame uv_frame(Vec3 p0, Vec3 p1, Vec3 p2, Vec2 uv0, Vec2 uv1, Vec2 uv2) {
  const Vec3 e1 = p1 - p0, e2 = p2 - p0;
  const Vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
  const float det = d1.x * d2.y - d2.x * d1.y;
  if (!(std::abs(det) > 0.0f) || !std::isfinite(det)) return {};
  const float inv = 1.0f / det;
  return UvFrame{(e1 * d2.y - e2 * d1.y) * inv, (e2 * d1.x - e1 * d2.x) * inv, true};
}

// Per-vertex tangents (MikkTSpace-compatible in spirit; src/scene/tangents.cpp): each triangle's
// ∂P/∂u and ∂P/∂v from its uv Jacobian, made orthogonal to each corner's normal (Gram–Schmidt),
// normalised and summed weighted by the corner's angle; then T = normalize(ΣT − (N·ΣT)N) and
// w = sign((N × T)·ΣB). Needs normals and uvs (a mesh without uvs gets none); vertices are not split
// where handedness changes (a mirrored uv seam), unlike MikkTSpace itself.
void compute_tangents(Mesh& mesh);

// The unit geometric normal of triangle `t`, from its counter-clockwise winding.
Vec3 face_normal(const Mesh& mesh, std::size_t t);

struct Bounds {
  Vec3 min{std::numeric_limits<float>::infinity()};
  Vec3 max{-std::numeric_limits<float>::infinity()};
  void extend(Vec3 p) { min = glm::min(min, p); max = glm::max(max, p); }
  bool empty() const { return min.x > max.x; }
  Vec3 center() const { return 0.5f * (min + max); }
  Vec3 extent() const { return max - min; }
};

}  // namespace shadelab
