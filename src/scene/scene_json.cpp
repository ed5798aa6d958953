// src/scene/scene_json.cpp — JSON scene files (SCENE_FORMAT.md): the document, camera, settings and
// materials. Lights and objects live in scene_json_lights.cpp and scene_json_objects.cpp.
#include <array>
#include <sstream>

#include <fmt/format.h>

#include "scene_json_sections.hpp"
#include "shadelab/core/input.hpp"
#include "shadelab/scene/load.hpp"

namespace shadelab {
namespace json {

std::string resolve_path(const std::filesystem::path& base_dir, const std::string& written) {
  const std::filesystem::path p(written);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (base_dir / p).lexically_normal().string();
}

namespace {

constexpr float kMaxShininess = 10000.0f;

Camera parse_camera(const JsonNode& node) {
  node.expect_object({"eye", "target", "up", "fov_y", "near", "far", "projection", "height"}, "the camera");
  Camera camera;
  if (auto v = node.find("projection"))
    camera.projection_type = v->one_of({"perspective", "orthographic"}) == "orthographic" ? Projection::orthographic
                                                                                          : Projection::perspective;
  if (auto v = node.find("height")) camera.height = v->positive();
  if (auto v = node.find("eye")) camera.eye = v->vec3();
  if (auto v = node.find("target")) camera.target = v->vec3();
  if (auto v = node.find("up")) camera.up = v->direction();
  if (auto v = node.find("fov_y")) {
    camera.fov_y = v->number();
    if (!(camera.fov_y > 0.0f && camera.fov_y < 180.0f))
      v->fail(fmt::format("expected a vertical field of view in degrees, 0 < fov_y < 180, got {}", camera.fov_y));
  }
  if (auto v = node.find("near")) camera.near = v->positive();
  if (auto v = node.find("far")) camera.far = v->number();
  if (!(camera.far > camera.near))
    node.at(node.has("far") ? "far" : "near").fail(fmt::format("expected far > near ({}), got far {}", camera.near, camera.far));
  // gluLookAt has no answer for these: there is no view direction, or no way to tell which way is up.
  const DVec3 forward = DVec3(camera.target) - DVec3(camera.eye);
  if (glm::length(forward) == 0.0)
    node.fail("expected the eye and the target at different points (there is no view direction)");
  const double sin_angle = glm::length(glm::cross(glm::normalize(forward), glm::normalize(DVec3(camera.up))));
  if (sin_angle < 1e-6) (node.has("up") ? node.at("up") : node).fail("expected an up vector not parallel to the view direction");
  return camera;
}

// "outline": true, a width in pixels, or {"width": 2, "crease_angle": 40, "color": [0, 0, 0]}.
OutlineSettings parse_outline(const JsonNode& node) {
  OutlineSettings o;
  if (node.raw().is_boolean()) {
    o.enabled = node.boolean();
    return o;
  }
  o.enabled = true;
  if (node.raw().is_number()) {
    o.width = static_cast<int>(node.integer_in(1, kMaxOutlineWidth));
    return o;
  }
  node.expect_object({"width", "crease_angle", "color"}, "the outline");
  if (auto v = node.find("width")) o.width = static_cast<int>(v->integer_in(1, kMaxOutlineWidth));
  if (auto v = node.find("crease_angle")) o.crease_angle = v->number_in(0.0f, 180.0f);
  if (auto v = node.find("color")) o.colour = v->color();
  return o;
}

RenderSettings parse_settings(const JsonNode& node) {
  node.expect_object({"width", "height", "lighting", "shading", "backend", "ambient", "background", "local_viewer",
                      "two_sided", "cull", "exposure", "output", "shadows", "spp", "seed", "max_depth", "samples",
                      "transparent", "path_brdf", "bands", "rim", "outline", "patch_size", "radiosity_threshold"},
                     "the settings");
  RenderSettings s;
  if (auto v = node.find("width")) s.width = static_cast<int>(v->integer_in(1, kMaxImageSide));
  if (auto v = node.find("height")) s.height = static_cast<int>(v->integer_in(1, kMaxImageSide));
  // The names come from settings.cpp, so the file and the command line accept the same words.
  if (auto v = node.find("lighting"))
    s.lighting = *parse_lighting_model(v->one_of({"lambert", "phong", "blinn-phong", "gl", "none", "toon", "gooch", "baked"}));
  if (auto v = node.find("shading")) s.shading = *parse_shading_model(v->one_of({"flat", "gouraud", "phong"}));
  if (auto v = node.find("backend")) s.backend = *parse_backend(v->one_of({"raster", "ray", "path", "radiosity"}));
  if (auto v = node.find("ambient")) s.ambient = v->color();
  if (auto v = node.find("background")) s.background = v->color();
  if (auto v = node.find("local_viewer")) s.local_viewer = v->boolean();
  if (auto v = node.find("two_sided")) s.two_sided = v->boolean();
  if (auto v = node.find("cull")) s.cull = *parse_cull_mode(v->one_of({"none", "back"}));
  if (auto v = node.find("exposure")) s.exposure = v->number_in(-64.0f, 64.0f);
  if (auto v = node.find("output")) s.output = parse_output_encoding(v->one_of({"srgb", "linear"}));
  // Keys this project adds to the format (never changing the meaning of the contract's own).
  if (auto v = node.find("shadows")) s.shadows = v->boolean();
  if (auto v = node.find("spp")) s.samples_per_pixel = static_cast<int>(v->integer_in(1, 1 << 20));
  if (auto v = node.find("seed")) s.seed = static_cast<std::uint64_t>(v->integer_in(0, std::int64_t{1} << 53));
  if (auto v = node.find("max_depth")) s.max_depth = static_cast<int>(v->integer_in(1, 1024));
  if (auto v = node.find("path_brdf")) s.path_brdf = *parse_path_brdf(v->one_of({"physical", "lecture"}));
  if (auto v = node.find("patch_size")) s.patch_size = v->number_in(0.0f, 1e6f);
  if (auto v = node.find("radiosity_threshold")) s.radiosity_threshold = v->number_in(1e-6f, 1.0f);
  if (auto v = node.find("samples")) {
    s.samples = static_cast<int>(v->integer_in(1, kMaxSamples));
    if (supersampling_grid(s.samples) == 0)
      v->fail(fmt::format("expected a perfect square (1, 4, 9, 16, ...), got {}", s.samples));
  }
  if (auto v = node.find("transparent")) s.transparent = v->boolean();
  // The toon model's bands and rim, and the outline pass.
  if (auto v = node.find("bands")) s.toon_bands = static_cast<int>(v->integer_in(1, kMaxToonBands));
  if (auto v = node.find("rim")) s.toon_rim = v->boolean();
  if (auto v = node.find("outline")) s.outline = parse_outline(*v);
  return s;
}

std::string parse_map_path(const JsonNode& node, const SceneParse& parse) {
  const std::string written = node.string();
  if (written.empty()) node.fail("expected a texture file path, got an empty string");
  // Textures are read by the shading module at render time; here we only anchor the path.
  return resolve_path(parse.base_dir, written);
}

// The fields of one side of a material; `side` is "a material" or "a material's back".
void parse_surface(const JsonNode& node, SurfaceMaterial& m, const SceneParse& parse, bool allow_back) {
  std::vector<std::string_view> keys{"ambient",  "diffuse",     "specular",   "shininess", "emission",
                                     "diffuse_map", "bump_map", "bump_scale", "normal_map", "wrap"};
  if (allow_back) keys.push_back("back");
  node.expect_object(keys, allow_back ? "a material" : "a material's back");
  if (auto v = node.find("ambient")) m.ambient = v->color();
  if (auto v = node.find("diffuse")) m.diffuse = v->color();
  if (auto v = node.find("specular")) m.specular = v->color();
  if (auto v = node.find("emission")) m.emission = v->color();
  if (auto v = node.find("shininess")) m.shininess = v->number_in(0.0f, kMaxShininess);
  if (auto v = node.find("diffuse_map")) m.diffuse_map = parse_map_path(*v, parse);
  if (auto v = node.find("bump_map")) m.bump_map = parse_map_path(*v, parse);
  if (auto v = node.find("bump_scale")) m.bump_scale = v->number();
  if (auto v = node.find("normal_map")) m.normal_map = parse_map_path(*v, parse);
  // A key this project adds: how uvs outside [0,1] address the maps (OpenGL's wrap modes).
  if (auto v = node.find("wrap")) {
    const std::string wrap = v->one_of({"repeat", "clamp", "mirror"});
    m.wrap = wrap == "clamp" ? TextureWrap::clamp : wrap == "mirror" ? TextureWrap::mirror : TextureWrap::repeat;
  }
}

void parse_materials(const JsonNode& node, SceneParse& parse) {
  if (!node.is_object()) node.fail("expected an object of named materials, e.g. {\"red\": {\"diffuse\": [0.8, 0, 0]}}");
  for (const auto& [name, value] : node.members()) {
    Material material;
    material.name = name;
    parse_surface(value, material.front, parse, true);
    // The back starts as the front, so "back" only names what differs.
    material.back = material.front;
    if (auto back = value.find("back")) parse_surface(*back, material.back, parse, false);
    parse.material_index[name] = static_cast<std::uint32_t>(parse.scene.materials.size());
    parse.scene.materials.push_back(std::move(material));
  }
}

}  // namespace
}  // namespace json

Scene parse_scene_json(const std::string& text, const std::string& path) {
  const nlohmann::json document = json::parse_document(text, path);
  const json::JsonNode root(document, "", path);
  root.expect_object({"camera", "settings", "materials", "lights", "objects", "description", "command"}, "a scene");
  // What the scene shows and the command that shows it, for `shadelab scenes`: text, not rendering input.
  for (const char* key : {"description", "command"})
    if (auto v = root.find(key)) v->string();

  Scene scene;
  scene.name = path;
  json::SceneParse parse{path, std::filesystem::path(path).parent_path(), scene, {}, {}, {}};
  if (auto v = root.find("camera")) scene.camera = json::parse_camera(*v);
  if (auto v = root.find("settings")) scene.settings = json::parse_settings(*v);
  // Materials before objects: objects name them.
  if (auto v = root.find("materials")) json::parse_materials(*v, parse);
  if (auto v = root.find("lights")) {
    std::array<bool, GlLight::kOpenGlLights> index_taken{};
    for (const json::JsonNode& light : v->elements()) {
      scene.lights.push_back(json::parse_light(light));
      // Two lights cannot both be GL_LIGHTi.
      if (const auto* gl = std::get_if<GlLight>(&scene.lights.back().source); gl && gl->index >= 0) {
        if (index_taken[static_cast<std::size_t>(gl->index)])
          light.at("index").fail(fmt::format("expected each index once; another gl light is already GL_LIGHT{}", gl->index));
        index_taken[static_cast<std::size_t>(gl->index)] = true;
      }
    }
  }
  if (auto v = root.find("objects")) json::parse_objects(*v, parse);
  return scene;
}

Scene load_scene_file(const std::string& path) {
  Scene scene = parse_scene_json(read_input_file(path), path);
  scene.sources.insert(scene.sources.begin(), path);
  return scene;
}

}  // namespace shadelab
