// src/scene/model_info.cpp — the numbers `shadelab info` prints about a loaded model.
#include "shadelab/scene/load.hpp"

namespace shadelab {

ModelStats model_stats(const ModelData& model) {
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
    for (const Vec3& p : mesh.positions) s.bounds.extend(p);  // world space: loaders bake node transforms
  }
  return s;
}

}  // namespace shadelab
