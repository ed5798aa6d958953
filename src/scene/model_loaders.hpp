// src/scene/model_loaders.hpp — the model-file loaders behind load_model (private to the scene module).
//
// Each loader reads one family of formats into a ModelData in world space and throws InputError for a
// file it cannot read; load_model then validates the result the same way for every format
// (finish_model: no non-finite positions, normals everywhere, a default material, no empty model).
#pragma once

#include <string>

#include "shadelab/scene/load.hpp"

namespace shadelab::detail {

// The crease angle for models that bring no normals: faces meeting at more than this keep a hard edge.
inline constexpr float kDefaultCreaseDegrees = 60.0f;

std::string lower_extension(const std::string& path);

ModelData load_obj(const std::string& path);     // obj_loader.cpp (tinyobjloader)
ModelData load_gltf(const std::string& path);    // gltf_loader.cpp (tinygltf; glTF 1.0 and Draco via assimp)
// stl_ply_loader.cpp (assimp): .stl, .ply, and the glTF files tinygltf cannot read (`why` says which).
ModelData load_with_assimp(const std::string& path, const std::string& why = {});

// Checks and repairs what every loader returns; throws InputError when nothing drawable is left.
void finish_model(ModelData& model, const std::string& path);

}  // namespace shadelab::detail
