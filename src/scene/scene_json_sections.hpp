// src/scene/scene_json_sections.hpp — the sections of a JSON scene file (private to scene/).
//
// scene_json.cpp reads the document, the camera, the settings and the materials;
// scene_json_lights.cpp the lights; scene_json_objects.cpp the objects and their transforms.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "json_reader.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab::json {

// What the sections share while one file is read.
struct SceneParse {
  std::string file;                  // for errors
  std::filesystem::path base_dir;    // relative paths are relative to the scene file
  Scene& scene;
  std::map<std::string, std::uint32_t> material_index;  // by name, as the "materials" section gives them
  std::optional<std::uint32_t> default_material;        // added once, for objects without "material"
  // Mesh files already loaded (one file may be placed several times): meshes and materials in `scene`.
  struct LoadedModel {
    std::vector<std::uint32_t> meshes;
    std::vector<std::uint32_t> materials;  // per mesh
    bool z_up = false;                     // the file's own up axis is +Z (ModelData::z_up)
  };
  std::map<std::string, LoadedModel> models;
  std::uint64_t triangles = 0;  // of every object so far, as placed: checked against the budget as each is added
};

// A path as written in the file, made absolute against the scene file's folder.
std::string resolve_path(const std::filesystem::path& base_dir, const std::string& written);

Light parse_light(const JsonNode& node);
void parse_objects(const JsonNode& node, SceneParse& parse);
Mat4 parse_transform(const JsonNode& node);

}  // namespace shadelab::json
