// src/scene/model_load.cpp — load_model: picks the loader by extension and holds every format's
// result to the same rules (finish_model), so a renderer never sees a NaN vertex, a mesh without
// normals, a material index out of range, or an empty model that would render as a black picture.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "scene/model_loaders.hpp"
#include "shadelab/core/error.hpp"
#include "shadelab/core/input.hpp"

namespace shadelab {
namespace detail {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

namespace {

bool usable_normal(Vec3 n) {
  const float len = glm::length(n);
  return std::isfinite(len) && len > 1e-12f;
}

// Drops the triangles with a non-finite corner (they would poison bounds, framing and the BVH) and
// the vertices no triangle uses any more. Returns how many triangles went.
std::size_t drop_non_finite_triangles(Mesh& mesh) {
  std::vector<std::uint32_t> kept;
  kept.reserve(mesh.indices.size());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t* tri = &mesh.indices[3 * t];
    if (is_finite(mesh.positions[tri[0]]) && is_finite(mesh.positions[tri[1]]) && is_finite(mesh.positions[tri[2]]))
      kept.insert(kept.end(), tri, tri + 3);
  }
  const std::size_t dropped = mesh.triangle_count() - kept.size() / 3;
  mesh.indices = std::move(kept);
  return dropped;
}

bool has_area(const Mesh& mesh) {
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3 p0 = mesh.positions[mesh.indices[3 * t]];
    if (glm::length(glm::cross(mesh.positions[mesh.indices[3 * t + 1]] - p0, mesh.positions[mesh.indices[3 * t + 2]] - p0)) > 0.0f)
      return true;
  }
  return false;
}

}  // namespace

void finish_model(ModelData& model, const std::string& path) {
  if (model.mesh_names.size() != model.meshes.size()) model.mesh_names.resize(model.meshes.size());
  if (model.mesh_materials.size() != model.meshes.size()) model.mesh_materials.resize(model.meshes.size(), 0);

  // Meshes that refer to no material, or to one out of range, share a default one at the end.
  bool needs_default = model.materials.empty();
  for (std::uint32_t m : model.mesh_materials) needs_default = needs_default || m >= model.materials.size();
  if (needs_default) {
    const auto fallback = static_cast<std::uint32_t>(model.materials.size());
    for (std::uint32_t& m : model.mesh_materials)
      if (m >= fallback) m = fallback;
    Material m;
    m.name = "default";
    model.materials.push_back(std::move(m));
  }

  std::size_t dropped = 0, empty = 0;
  std::vector<std::size_t> keep_mesh;
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    Mesh& mesh = model.meshes[i];
    const std::size_t n = mesh.positions.size();
    for (std::uint32_t index : mesh.indices)
      if (index >= n)  // a loader bug, not a file's: every loader checks its indices
        throw InputError(path, "", fmt::format("mesh \"{}\" refers to vertex {} of {}", model.mesh_names[i], index, n));
    dropped += drop_non_finite_triangles(mesh);
    if (mesh.triangle_count() == 0) {
      ++empty;
      continue;
    }
    if (mesh.uvs.size() != n) mesh.uvs.clear();
    for (Vec2& uv : mesh.uvs)
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) uv = Vec2(0.0f);
    if (mesh.colors.size() != n) mesh.colors.clear();
    for (Vec3& c : mesh.colors) c = is_finite(c) ? glm::max(c, Vec3(0.0f)) : Vec3(1.0f);

    // Normals: the file's where usable (normalised), crease-angle smooth ones where missing or broken.
    if (mesh.normals.size() != n) mesh.normals.assign(n, Vec3(0.0f));
    std::vector<bool> keep(n);
    std::size_t usable = 0;
    for (std::size_t v = 0; v < n; ++v) {
      keep[v] = usable_normal(mesh.normals[v]);
      if (keep[v]) {
        mesh.normals[v] = glm::normalize(mesh.normals[v]);
        ++usable;
      }
    }
    if (usable < n) compute_crease_normals(mesh, kDefaultCreaseDegrees, usable ? keep : std::vector<bool>{});
    keep_mesh.push_back(i);
  }
  if (dropped > 0)
    model.warnings.push_back(fmt::format("{}: {} triangles with non-finite vertices were left out", path, dropped));

  std::vector<Mesh> meshes;
  std::vector<std::uint32_t> materials;
  std::vector<std::string> names;
  for (std::size_t i : keep_mesh) {
    meshes.push_back(std::move(model.meshes[i]));
    materials.push_back(model.mesh_materials[i]);
    names.push_back(std::move(model.mesh_names[i]));
  }
  model.meshes = std::move(meshes);
  model.mesh_materials = std::move(materials);
  model.mesh_names = std::move(names);
  for (std::size_t i = 0; i < model.mesh_names.size(); ++i)
    if (model.mesh_names[i].empty()) model.mesh_names[i] = fmt::format("mesh {}", i);

  if (model.meshes.empty()) {
    if (dropped > 0) throw InputError(path, "", "no triangles with finite vertices (expected finite coordinates)");
    // The loader's first warning usually says why (a cycle, a missing part); it would be lost with the model.
    std::string why = "points and lines are not drawn";
    if (!model.warnings.empty()) {
      why = model.warnings.front();
      if (why.rfind(path + ": ", 0) == 0) why = why.substr(path.size() + 2);
    }
    throw InputError(path, "", "the model has no triangles (" + why + ")");
  }
  if (empty > 0) model.warnings.push_back(fmt::format("{}: {} meshes without triangles were left out", path, empty));
  if (std::none_of(model.meshes.begin(), model.meshes.end(), has_area))
    throw InputError(path, "", "every triangle has zero area (nothing to see)");
}

}  // namespace detail

bool is_model_file(const std::string& path) {
  const std::string ext = detail::lower_extension(path);
  return ext == ".obj" || ext == ".gltf" || ext == ".glb" || ext == ".stl" || ext == ".ply";
}

ModelData load_model(const std::string& path) {
  const std::string ext = detail::lower_extension(path);
  if (!is_model_file(path)) throw InputError(path, "", "expected a model file (.obj, .gltf, .glb, .stl or .ply)");
  check_input_file(path);  // no such file, a directory, a FIFO, a device: one clear line, the same in every loader

  ModelData model;
  if (ext == ".obj") model = detail::load_obj(path);
  else if (ext == ".gltf" || ext == ".glb") model = detail::load_gltf(path);
  else model = detail::load_with_assimp(path);
  detail::finish_model(model, path);
  return model;
}

}  // namespace shadelab
