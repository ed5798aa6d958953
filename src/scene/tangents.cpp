// src/scene/tangents.cpp — per-vertex tangent frames for normal mapping.
//
// Owns: compute_tangents (mesh.hpp). MikkTSpace (Mikkelsen 2008) in spirit: per-corner tangents from
// the triangle's uv Jacobian, projected into the corner's tangent plane and weighted by the corner's
// angle, so that the result does not depend on how a surface is cut into triangles; the bitangent is
// not stored but rebuilt as w·(N × T), as a MikkTSpace-baked normal map expects.
#include <cmath>

#include "shadelab/scene/mesh.hpp"

namespace shadelab {
namespace {

// v − (n·v)n, normalised; zero where v is (nearly) along n.
Vec3 tangent_plane_direction(Vec3 v, Vec3 n) {
  const Vec3 t = v - glm::dot(n, v) * n;
  const float len = glm::length(t);
  return len > 1e-20f ? t / len : Vec3(0.0f);
}

// The angle of the triangle at corner p between edges to a and b.
float corner_angle(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 e1 = a - p, e2 = b - p;
  const float l1 = glm::length(e1), l2 = glm::length(e2);
  if (!(l1 > 0.0f) || !(l2 > 0.0f)) return 0.0f;
  return std::acos(glm::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0f, 1.0f));
}

// Any unit vector perpendicular to n, for a vertex no usable triangle gives a tangent.
Vec3 any_perpendicular(Vec3 n) {
  if (!(glm::length(n) > 0.0f)) return Vec3(1.0f, 0.0f, 0.0f);
  const Vec3 axis = std::abs(n.x) < 0.9f ? Vec3(1.0f, 0.0f, 0.0f) : Vec3(0.0f, 1.0f, 0.0f);
  return glm::normalize(glm::cross(axis, n));
}

}  // namespace

void compute_tangents(Mesh& mesh) {
  const std::size_t n = mesh.vertex_count();
  mesh.tangents.clear();
  if (mesh.uvs.size() != n || mesh.normals.size() != n) return;
  std::vector<Vec3> t_sum(n, Vec3(0.0f)), b_sum(n, Vec3(0.0f));
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    std::uint32_t v[3];
    for (int k = 0; k < 3; ++k) v[k] = mesh.indices[3 * t + static_cast<std::size_t>(k)];
    if (v[0] >= n || v[1] >= n || v[2] >= n) continue;
    const UvFrame frame = uv_frame(mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]], mesh.uvs[v[0]],
                                   mesh.uvs[v[1]], mesh.uvs[v[2]]);
    if (!frame.valid) continue;  // degenerate uvs: no direction to contribute
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
      const float weight = corner_angle(mesh.positions[a], mesh.positions[b], mesh.positions[c]);
      t_sum[a] += weight * tangent_plane_direction(frame.dp_du, mesh.normals[a]);
      b_sum[a] += weight * tangent_plane_direction(frame.dp_dv, mesh.normals[a]);
    }
  }
  mesh.tangents.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 normal = mesh.normals[i];
    Vec3 tangent = tangent_plane_direction(t_sum[i], normal);
    if (tangent == Vec3(0.0f)) tangent = any_perpendicular(normal);
    // Handedness: which way the summed ∂P/∂v points relative to N × T (MikkTSpace's bitangent sign).
    const float w = glm::dot(glm::cross(normal, tangent), b_sum[i]) < 0.0f ? -1.0f : 1.0f;
    mesh.tangents[i] = Vec4(tangent, w);
  }
}

}  // namespace shadelab
