// shadelab/scene/load.hpp — making a Scene from a file or a built-in name.
//
// Every loader validates what it reads and throws InputError naming the file, the line or JSON
// path, and what was expected.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/scene/framing.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

// A JSON scene file exactly as SCENE_FORMAT.md specifies it.
Scene load_scene_file(const std::string& path);
// Parses scene JSON text; `path` names it in errors and anchors relative file paths.
Scene parse_scene_json(const std::string& text, const std::string& path);

// A camera a model file brings (glTF), placed by its node's world transform.
struct ModelCamera {
  std::string name;
  Camera camera;  // perspective or orthographic, as the file says
};

// The meshes, materials, lights and cameras of a model file: .obj (+ .mtl), .gltf/.glb, .stl, .ply.
// Meshes are in world space: a glTF node hierarchy's transforms are baked into the positions (and the
// inverse transpose into the normals), one Mesh per primitive per node that instances it.
struct ModelData {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<std::uint32_t> mesh_materials;  // material index per mesh
  std::vector<std::string> mesh_names;        // per mesh: the object / node / primitive it came from
  std::vector<Light> lights;                  // world space (glTF KHR_lights_punctual)
  std::vector<ModelCamera> cameras;           // world space (glTF cameras)
  // Every texture the materials refer to: a file path, or "embedded:N" for embedded_textures[N]
  // (images inside a .glb or a data: URI, decoded as stored: 8-bit values / 255, no transfer curve undone).
  std::vector<std::string> textures;
  std::vector<Image> embedded_textures;
  bool two_sided = false;  // some material asks to be lit on both sides (glTF doubleSided)
  // The file's +Z is up (STL, as CAD and 3D-printing tools write it): its default up axis (UpAxis
  // below). The meshes themselves stay in the file's coordinates.
  bool z_up = false;
  std::vector<std::string> warnings;
};
ModelData load_model(const std::string& path);

// Which of a model file's axes is up. One rule wherever a model file is used (render, sheet, a scene
// file's "mesh", info): an STL file is +Z up, every other format +Y up, unless the user says
// otherwise ("up" on a scene file's mesh object, --up on the command line).
enum class UpAxis { y, z };
// "y" or "z"; nullopt for anything else.
std::optional<UpAxis> up_axis_named(std::string_view name);
// `chosen` when given, else the file's own (z for STL, y otherwise).
UpAxis model_up_axis(const ModelData& model, std::optional<UpAxis> chosen = std::nullopt);
// The turn that brings a file's up axis to our +Y: the identity for y; for z, −90° about +X
// (glRotate), so the file's +Z becomes +Y and its +Y becomes −Z.
Mat4 up_axis_turn(UpAxis up);
bool is_model_file(const std::string& path);  // by extension: .obj .gltf .glb .stl .ply

// What `shadelab info` prints about a loaded model.
struct ModelStats {
  std::size_t meshes = 0, triangles = 0, vertices = 0, materials = 0, textures = 0, lights = 0, cameras = 0;
  std::size_t meshes_with_normals = 0, meshes_with_uvs = 0, meshes_with_colors = 0;
  Bounds bounds;  // world space, turned by up_axis_turn as the renderer turns the model
};
ModelStats model_stats(const ModelData& model, std::optional<UpAxis> up = std::nullopt);

// The lights a model scene uses: the file's own, scaled to a visible exposure where the file's
// units would leave the model black or white (with a warning), or the default rig when it has none.
// Exposed for tests; scene_from_model calls it.
void light_model_scene(Scene& scene, std::vector<Light> file_lights);

// How scene_from_model points its camera.
struct ModelFraming {
  ViewDirection direction = kThreeQuarterView;
  Projection projection = Projection::perspective;
  std::optional<double> aspect;   // width / height of the picture to come; default: the scene settings'
  bool camera_from_file = false;  // the file's first camera instead of a framed one (InputError if none)
  std::optional<UpAxis> up;       // the file's up axis; default: the format's (model_up_axis)
};

// Moves a model's materials and embedded images into `scene` (renumbering "embedded:N" references),
// and returns the index of its first material. A texture file the model names but that does not
// exist is a warning and the map is dropped: model files come from elsewhere and often name textures
// they do not ship (a scene file's own maps stay strict).
std::uint32_t adopt_model_materials(Scene& scene, ModelData& model, const std::string& path);

// A scene around a model file: the model framed (frame_camera) from `framing.direction`, or seen
// through the file's own camera, and lit by the file's lights or by a default rig placed around the
// camera.
Scene scene_from_model(const std::string& path, const ModelFraming& framing = {});

// The built-in scenes: "showcase" (the default), "cornell", "spheres".
std::vector<std::string> builtin_scene_names();
std::string builtin_scene_description(const std::string& name);
bool is_builtin_scene(const std::string& name);
Scene make_builtin_scene(const std::string& name);

// Whatever a user typed: a built-in name, a .json scene, or a model file.
Scene load_any(const std::string& name_or_path);

}  // namespace shadelab
