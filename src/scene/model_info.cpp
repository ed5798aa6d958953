// src/scene/model_info.cpp — the numbers `shadelab info` prints about a loaded model.
#include "shadelab/core/transform.hpp"
#include "shadelab/scene/load.hpp"

namespace shadelab {

std::optional<UpAxis> up_axis_named(std::string_view name) {
  if (name == "y") return UpAxis::y;
  if (name == "z") return UpAxis::z;
  return std::nullopt;
}

UpAxis model_up_axis(const ModelData& model, std::optional<UpAxis> chosen) {
  return chosen.value_or(model.z_up ? UpAxis::z : UpAxis::y);
}

// rotate(−90°, +X) written out, so that its zeros are exact: (x, y, z) → (x, z, −y).
Mat4 up_axis_turn(UpAxis up) {
  Mat4 turn(1.0f);
  if (up == UpAxis::z) {
    turn[1] = Vec4(0.0f, 0.0f, -1.0f, 0.0f);  // the file's +Y goes to −Z
    turn[2] = Vec4(0.0f, 1.0f, 0.0f, 0.0f);   // the file's +Z goes to +Y
  }
  return turn;
}

ModelStats model_stats(const ModelData& model, std::optional<UpAxis> up) {
  const Mat4 turn = up_axis_turn(model_up_axis(model, up));
  ModelStats s;
  s.meshes = model.meshes.size();
  s.materials = model.materials.size();
  s.textures = model.textures.size();
  s.lights = model.lights.size();
  s.cameras = model.cameras.size();
  for (const Mesh& mesh : model.meshes) {
    s.triangles += mesh.triangle_count();
    s.vertices += mesh.vertex_count();
    s.meshes_with_normals += !mesh.normals.empty();
    s.meshes_with_uvs += !mesh.uvs.empty();
    s.meshes_with_colors += !mesh.colors.empty();
    // World space: loaders bake node transforms; the up axis is turned as the renderer turns it.
    for (const Vec3& p : mesh.positions) s.bounds.extend(transform_point(turn, p));
  }
  return s;
}

}  // namespace shadelab
