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
