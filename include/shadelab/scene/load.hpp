// shadelab/scene/load.hpp — making a Scene from a file or a built-in name.
//
// Every loader validates what it reads and throws InputError naming the file, the line or JSON
// path, and what was expected.
#pragma once

#include <string>
#include <vector>

#include "shadelab/scene/scene.hpp"

namespace shadelab {

// A JSON scene file exactly as SCENE_FORMAT.md specifies it.
Scene load_scene_file(const std::string& path);
// Parses scene JSON text; `path` names it in errors and anchors relative file paths.
Scene parse_scene_json(const std::string& text, const std::string& path);

// The meshes and materials of a model file (.obj with its .mtl), in the file's own coordinates.
struct ModelData {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<std::uint32_t> mesh_materials;  // material index per mesh
  std::vector<std::string> warnings;
};
ModelData load_model(const std::string& path);

// A scene around a model file: the model framed by a three-quarter view and lit by a default rig.
Scene scene_from_model(const std::string& path);

// Places the camera so that the scene's bounds fill the view from a three-quarter angle.
void frame_camera(Scene& scene);

// The built-in scenes: "showcase" (the default), "cornell", "spheres".
std::vector<std::string> builtin_scene_names();
std::string builtin_scene_description(const std::string& name);
bool is_builtin_scene(const std::string& name);
Scene make_builtin_scene(const std::string& name);

// Whatever a user typed: a built-in name, a .json scene, or a model file.
Scene load_any(const std::string& name_or_path);

}  // namespace shadelab
