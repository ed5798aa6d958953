// src/scene/load_any.cpp — what a user typed on the command line: a built-in name, a scene file or
// a model file.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "shadelab/core/error.hpp"
#include "shadelab/scene/load.hpp"

namespace shadelab {

Scene load_any(const std::string& name_or_path) {
  if (is_builtin_scene(name_or_path)) return make_builtin_scene(name_or_path);
  std::error_code ec;
  if (std::filesystem::is_directory(name_or_path, ec))
    throw InputError(name_or_path, "", "expected a scene or model file, but this is a directory");

  std::string ext = std::filesystem::path(name_or_path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".json") return load_scene_file(name_or_path);
  if (is_model_file(name_or_path)) return scene_from_model(name_or_path);

  std::string names;
  for (const std::string& n : builtin_scene_names()) names += (names.empty() ? "" : ", ") + n;
  throw InputError(name_or_path, "",
                   "expected a scene file (.json), a model file (.obj, .gltf, .glb, .stl, .ply) or one of the built-in scenes: " + names);
}

}  // namespace shadelab
