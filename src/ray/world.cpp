// src/ray/world.cpp — flattening a Scene into world-space triangles.
//
// Owns: the model-to-world transform of positions and normals for the ray back end, and ray offsets.
// Must not touch: the Scene (read only), shading.
#include "shadelab/ray/world.hpp"

#include "shadelab/core/transform.hpp"

namespace shadelab {

Vec3 WorldGeometry::normal_at(std::size_t t, Vec3 b) const {
  const Vec3 n = b.x * normals[vertex(t, 0)] + b.y * normals[vertex(t, 1)] + b.z * normals[vertex(t, 2)];
  const float len = glm::length(n);
  return len > 0.0f ? n / len : flat_normals[t];
}

float WorldGeometry::area(std::size_t t) const {
  const Vec3 p0 = positions[vertex(t, 0)], p1 = positions[vertex(t, 1)], p2 = positions[vertex(t, 2)];
  return 0.5f * glm::length(glm::cross(p1 - p0, p2 - p0));
}

WorldGeometry build_world_geometry(const Scene& scene, int threads, Accelerator accelerator) {
  WorldGeometry w;
  std::size_t vertex_total = 0, triangle_total = 0;
  for (const Object& o : scene.objects) {
    vertex_total += scene.meshes[o.mesh].vertex_count();
    triangle_total += scene.meshes[o.mesh].triangle_count();
  }
  w.positions.reserve(vertex_total);
  w.normals.reserve(vertex_total);
  w.indices.reserve(3 * triangle_total);
  w.triangle_material.reserve(triangle_total);
  w.triangle_object.reserve(triangle_total);
  w.geometric_normals.reserve(triangle_total);
  w.flat_normals.reserve(triangle_total);
  std::vector<WorldTriangle> triangles;  // for the accelerator's build, which keeps its own copy
  triangles.reserve(triangle_total);

  // Texturing attributes only where some object has them: an untextured scene carries none.
  const auto normal_mapped = [&](const Object& o) {
    if (o.material >= scene.materials.size() || o.mesh >= scene.meshes.size()) return false;
    const Material& m = scene.materials[o.material];
    const Mesh& mesh = scene.meshes[o.mesh];
    return (!m.front.normal_map.empty() || !m.back.normal_map.empty()) && mesh.uvs.size() == mesh.positions.size() &&
           !mesh.uvs.empty();
  };
  bool any_uvs = false, any_colors = false, any_tangents = false;
  for (const Object& o : scene.objects) {
    const Mesh& mesh = scene.meshes[o.mesh];
    any_uvs |= !mesh.uvs.empty() && mesh.uvs.size() == mesh.positions.size();
    any_colors |= !mesh.colors.empty() && mesh.colors.size() == mesh.positions.size();
    any_tangents |= normal_mapped(o);
  }
  if (any_uvs) w.uvs.reserve(vertex_total);
  if (any_colors) w.colors.reserve(vertex_total);
  if (any_tangents) w.tangents.reserve(vertex_total);

  float scale = 1e-3f;
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
    const Object& object = scene.objects[oi];
    const Mesh* mesh = &scene.meshes[object.mesh];
    const bool wants_tangents = any_tangents && normal_mapped(object) && mesh->tangents.size() != mesh->positions.size();
    Mesh completed;
    if (mesh->normals.size() != mesh->positions.size() || wants_tangents) {  // smooth normals where missing
      completed = *mesh;
      if (completed.normals.size() != completed.positions.size()) compute_smooth_normals(completed);
      if (wants_tangents) compute_tangents(completed);
      mesh = &completed;
    }
    const float handedness = glm::determinant(Mat3(object.transform)) < 0.0f ? -1.0f : 1.0f;
    const bool has_uvs = mesh->uvs.size() == mesh->positions.size(), has_colors = mesh->colors.size() == mesh->positions.size();
    const bool has_tangents = mesh->tangents.size() == mesh->positions.size();
    for (std::size_t v = 0; v < mesh->vertex_count(); ++v) {
      if (any_uvs) w.uvs.push_back(has_uvs ? mesh->uvs[v] : Vec2(0.0f));
      if (any_colors) w.colors.push_back(has_colors ? mesh->colors[v] : Vec3(1.0f));
      if (any_tangents) {
        const Vec4 t = has_tangents ? mesh->tangents[v] : Vec4(0.0f);
        w.tangents.push_back(Vec4(Mat3(object.transform) * Vec3(t), t.w * handedness));
      }
    }
    const Mat3 to_world_normal = normal_matrix(object.transform);
    const bool mirrored = glm::determinant(Mat3(object.transform)) < 0.0f;
    const auto base = static_cast<std::uint32_t>(w.positions.size());
    for (std::size_t v = 0; v < mesh->vertex_count(); ++v) {
      const Vec3 p = transform_point(object.transform, mesh->positions[v]);
      const Vec3 n = to_world_normal * mesh->normals[v];
      const float len = glm::length(n);
      w.positions.push_back(p);
      w.normals.push_back(len > 0.0f ? n / len : Vec3(0.0f, 1.0f, 0.0f));
      scale = glm::max(scale, max_component(glm::abs(p)));
    }
    for (std::size_t t = 0; t < mesh->triangle_count(); ++t) {
      WorldTriangle tri;
      std::uint32_t idx[3];
      for (int k = 0; k < 3; ++k) {
        idx[k] = base + mesh->indices[3 * t + static_cast<std::size_t>(k)];
        w.indices.push_back(idx[k]);
      }
      tri.p0 = w.positions[idx[0]];
      tri.p1 = w.positions[idx[1]];
      tri.p2 = w.positions[idx[2]];
      const Vec3 cross = glm::cross(tri.p1 - tri.p0, tri.p2 - tri.p0);
      const float len = glm::length(cross);
      const Vec3 ng = len > 0.0f ? cross / len : Vec3(0.0f);
      w.geometric_normals.push_back(ng);
      // N·(e1 × e2) transforms as det(M)·(M^-T)(e1 × e2): the outward normal is ng flipped when mirrored.
      w.flat_normals.push_back(len > 0.0f ? (mirrored ? -ng : ng) : Vec3(0.0f, 1.0f, 0.0f));
      w.triangle_material.push_back(object.material);
      w.triangle_object.push_back(static_cast<std::uint32_t>(oi));
      triangles.push_back(tri);
    }
  }
  w.scale = scale;
  w.accelerator = SceneAccelerator(triangles, accelerator, threads);
  return w;
}

Vec3 offset_ray_origin(Vec3 p, Vec3 ng, Vec3 direction, float magnitude) {
  // 2^-16 relative: a few hundred ulps of the coordinates, far above the hit point's rounding error.
  constexpr float kRelativeOffset = 1.0f / 65536.0f;
  const float side = glm::dot(ng, direction) >= 0.0f ? 1.0f : -1.0f;
  return p + (side * kRelativeOffset * magnitude) * ng;
}

float hit_magnitude(const WorldGeometry& world, std::size_t t, Vec3 p) {
  float m = max_component(glm::abs(p));
  for (int k = 0; k < 3; ++k) m = glm::max(m, max_component(glm::abs(world.positions[world.vertex(t, k)])));
  return glm::max(m, 1e-3f * world.scale);
}

SurfaceAttributes surface_attributes(const WorldGeometry& world, std::size_t t, Vec3 b) {
  SurfaceAttributes a;
  a.uv = world.uv_at(t, b);
  const UvFrame frame = uv_frame(world.positions[world.vertex(t, 0)], world.positions[world.vertex(t, 1)],
                                 world.positions[world.vertex(t, 2)], world.uv(t, 0), world.uv(t, 1), world.uv(t, 2));
  a.dp_du = frame.dp_du;
  a.dp_dv = frame.dp_dv;
  a.tangent = world.tangent_at(t, b);
  a.colour = world.color_at(t, b);
  return a;
}

}  // namespace shadelab
