// src/scene/gltf_accessors.hpp — what the glTF loader's files share (private to the scene module):
// bounds-checked accessor reading (gltf_accessors.cpp) and the material mapping (gltf_materials.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "shadelab/scene/load.hpp"

namespace shadelab::detail {

struct GltfContext {
  const tinygltf::Model& model;
  const std::string& path;  // for errors
};

// An accessor's elements as doubles, `components` per element (normalized integers already divided).
struct AccessorData {
  std::vector<double> values;
  std::size_t count = 0;
  int components = 0;
  int component_type = 0;
};

// Throws InputError (where = `where` and the accessor) for any reference or range out of bounds.
AccessorData read_accessor(const GltfContext& c, int index, const std::string& where);
// Scalar unsigned indices, each checked to be below `vertex_count`.
std::vector<std::uint32_t> read_indices(const GltfContext& c, int index, std::size_t vertex_count, const std::string& where);

// The file's materials in order (model.materials), with the metallic-roughness → Phong mapping, the
// textures they use (model.textures / embedded_textures) and doubleSided (model.two_sided).
void convert_gltf_materials(const GltfContext& c, ModelData& model);

}  // namespace shadelab::detail
