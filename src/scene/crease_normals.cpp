// src/scene/crease_normals.cpp — smooth vertex normals that keep hard edges (the crease angle),
// for model files that bring no normals (STL always, OBJ and PLY often).
//
// Why split vertices: a vertex carries one normal, so a cube corner shared by three faces at 90°
// must become three vertices to look like a cube; a sphere's vertices, whose faces meet at a few
// degrees, stay shared and smooth. Positions are grouped by value, not by index, because files
// (STL above all, OBJ at uv seams) repeat a position under several vertex indices.
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "shadelab/scene/mesh.hpp"

namespace shadelab {
namespace {

struct PositionKey {
  std::uint32_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    return (static_cast<std::size_t>(k.x) * 73856093u) ^ (static_cast<std::size_t>(k.y) * 19349663u) ^
           (static_cast<std::size_t>(k.z) * 83492791u);
  }
};
PositionKey key_of(Vec3 p) {
  p += Vec3(0.0f);  // -0 and +0 are one position
  PositionKey k{};
  std::memcpy(&k.x, &p.x, 4);
  std::memcpy(&k.y, &p.y, 4);
  std::memcpy(&k.z, &p.z, 4);
  return k;
}

// A new vertex is an old vertex with one of its corner normals.
struct SplitKey {
  std::uint32_t vertex;
  PositionKey normal;
  bool operator==(const SplitKey&) const = default;
};
struct SplitHash {
  std::size_t operator()(const SplitKey& k) const { return PositionHash{}(k.normal) * 31u + k.vertex; }
};

}  // namespace

void compute_crease_normals(Mesh& mesh, float crease_degrees, const std::vector<bool>& keep) {
  const std::size_t triangles = mesh.triangle_count();
  const std::size_t vertices = mesh.positions.size();
  const double cos_crease = std::cos(static_cast<double>(radians(crease_degrees)));

  // Face normals: |e1 × e2| = 2·area weights each face by its area in the sums below.
  std::vector<DVec3> area_normal(triangles), unit_normal(triangles);
  std::vector<bool> degenerate(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const DVec3 p0(mesh.positions[mesh.indices[3 * t]]), p1(mesh.positions[mesh.indices[3 * t + 1]]),
        p2(mesh.positions[mesh.indices[3 * t + 2]]);
    area_normal[t] = glm::cross(p1 - p0, p2 - p0);
    const double len = glm::length(area_normal[t]);
    degenerate[t] = !(len > 0.0) || !std::isfinite(len);
    unit_normal[t] = degenerate[t] ? DVec3(0.0) : area_normal[t] / len;
    if (degenerate[t]) area_normal[t] = DVec3(0.0);
  }

  // The triangles around each position (by value), in triangle order, so that two corners with the
  // same set of smoothing faces sum them in the same order and get bit-identical normals.
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> group_of;
  std::vector<std::uint32_t> vertex_group(vertices);
  for (std::size_t v = 0; v < vertices; ++v)
    vertex_group[v] = group_of.emplace(key_of(mesh.positions[v]), static_cast<std::uint32_t>(group_of.size())).first->second;
  std::vector<std::uint32_t> start(group_of.size() + 1, 0);
  for (std::uint32_t index : mesh.indices) ++start[vertex_group[index] + 1];
  for (std::size_t g = 0; g < group_of.size(); ++g) start[g + 1] += start[g];
  std::vector<std::uint32_t> around(mesh.indices.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t c = 0; c < mesh.indices.size(); ++c)
    around[fill[vertex_group[mesh.indices[c]]]++] = static_cast<std::uint32_t>(c / 3);

  const bool keeping = keep.size() == vertices;
  Mesh out;
  out.indices.resize(mesh.indices.size());
  std::unordered_map<SplitKey, std::uint32_t, SplitHash> new_vertex;
  for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
    const std::uint32_t v = mesh.indices[c];
    const std::size_t t = c / 3;
    Vec3 normal;
    if (keeping && keep[v]) {
      normal = mesh.normals[v];
    } else {
      DVec3 sum(0.0);
      const std::uint32_t g = vertex_group[v];
      for (std::uint32_t k = start[g]; k < start[g + 1]; ++k) {
        const std::uint32_t other = around[k];
        // A degenerate face has no direction of its own: its corners take the plain smooth normal.
        if (degenerate[t] || glm::dot(unit_normal[t], unit_normal[other]) >= cos_crease) sum += area_normal[other];
      }
      const double len = glm::length(sum);
      normal = len > 0.0 && std::isfinite(len) ? Vec3(sum / len) : Vec3(unit_normal[t]);
      if (normal == Vec3(0.0f)) normal = Vec3(0.0f, 1.0f, 0.0f);
    }
    auto [it, inserted] = new_vertex.emplace(SplitKey{v, key_of(normal)}, static_cast<std::uint32_t>(out.positions.size()));
    if (inserted) {
      out.positions.push_back(mesh.positions[v]);
      out.normals.push_back(normal);
      if (mesh.uvs.size() == vertices) out.uvs.push_back(mesh.uvs[v]);
      if (mesh.colors.size() == vertices) out.colors.push_back(mesh.colors[v]);
    }
    out.indices[c] = it->second;
  }
  mesh = std::move(out);
}

}  // namespace shadelab
