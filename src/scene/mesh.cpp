#include "shadelab/scene/mesh.hpp"

namespace shadelab {

void compute_smooth_normals(Mesh& mesh) {
  std::vector<DVec3> sum(mesh.positions.size(), DVec3(0.0));
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
    const DVec3 p0(mesh.positions[i0]), p1(mesh.positions[i1]), p2(mesh.positions[i2]);
    // |e1 × e2| = 2·area: the un-normalised cross product weights each face by its area.
    const DVec3 n = glm::cross(p1 - p0, p2 - p0);
    sum[i0] += n;
    sum[i1] += n;
    sum[i2] += n;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t v = 0; v < sum.size(); ++v) {
    const double len = glm::length(sum[v]);
    mesh.normals[v] = len > 0.0 ? Vec3(sum[v] / len) : Vec3(0.0f, 1.0f, 0.0f);
  }
}

Vec3 face_normal(const Mesh& mesh, std::size_t t) {
  const Vec3 p0 = mesh.positions[mesh.indices[3 * t]];
  const Vec3 p1 = mesh.positions[mesh.indices[3 * t + 1]];
  const Vec3 p2 = mesh.positions[mesh.indices[3 * t + 2]];
  const Vec3 n = glm::cross(p1 - p0, p2 - p0);
  const float len = glm::length(n);
  return len > 0.0f ? n / len : Vec3(0.0f, 1.0f, 0.0f);
}

}  // namespace shadelab
