// src/scene/scene_json_objects.cpp — the "objects" section of a JSON scene: mesh files and
// primitives, the material each uses, and the transform that places it (P' = T·R·S·P).
#include <algorithm>
#include <array>
#include <cctype>

#include <fmt/format.h>

#include "scene_json_sections.hpp"
#include "shadelab/core/input.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"

namespace shadelab::json {
namespace {

// Enough for any picture (a 2048 × 2048 sphere is 8 M triangles), and it keeps a typo from asking
// for 10^12 triangles.
constexpr std::int64_t kMaxSegments = 2048;

std::array<int, 2> parse_segments(const JsonNode& node, int min_u, int min_v) {
  const std::vector<JsonNode> e = node.elements();
  if (e.size() != 2) node.fail(fmt::format("expected an array of 2 integers [u, v], got {} elements", e.size()));
  return {static_cast<int>(e[0].integer_in(min_u, kMaxSegments)), static_cast<int>(e[1].integer_in(min_v, kMaxSegments))};
}

Vec2 parse_positive_pair(const JsonNode& node) {
  const Vec2 v = node.vec2();
  if (!(v.x > 0.0f && v.y > 0.0f)) node.fail("expected two numbers > 0");
  return v;
}

// Adds `triangles` to the scene's count and checks the budget, before the mesh is made.
void count_triangles(SceneParse& parse, const JsonNode& node, std::uint64_t triangles) {
  parse.triangles += triangles;
  if (parse.triangles > input_limits().triangles)
    node.fail(fmt::format("the scene's objects need {} triangles so far, over the limit of {} (raise it with --max-triangles)",
                          parse.triangles, input_limits().triangles));
}

// A U × V grid of quads: at most 2·U·V triangles (a sphere's pole rows have one each).
std::uint64_t grid_triangles(const std::array<int, 2>& seg) {
  return 2 * static_cast<std::uint64_t>(seg[0]) * static_cast<std::uint64_t>(seg[1]);
}

Mesh parse_primitive(const JsonNode& node, SceneParse& parse) {
  const std::string kind = node.at("primitive").one_of({"sphere", "plane", "cube", "torus"});
  if (kind == "sphere") {
    node.expect_object({"primitive", "material", "transform", "radius", "segments"}, "a sphere");
    const float radius = node.has("radius") ? node.at("radius").positive() : 1.0f;
    const auto seg = node.has("segments") ? parse_segments(node.at("segments"), 3, 2) : std::array<int, 2>{32, 16};
    count_triangles(parse, node, grid_triangles(seg));
    return make_sphere(radius, seg[0], seg[1]);
  }
  if (kind == "plane") {
    node.expect_object({"primitive", "material", "transform", "size", "segments"}, "a plane");
    const Vec2 size = node.has("size") ? parse_positive_pair(node.at("size")) : Vec2(2.0f);
    const auto seg = node.has("segments") ? parse_segments(node.at("segments"), 1, 1) : std::array<int, 2>{1, 1};
    count_triangles(parse, node, grid_triangles(seg));
    return make_plane(size, seg[0], seg[1]);
  }
  if (kind == "cube") {
    node.expect_object({"primitive", "material", "transform", "size"}, "a cube");
    count_triangles(parse, node, 12);
    return make_cube(node.has("size") ? node.at("size").positive() : 2.0f);
  }
  node.expect_object({"primitive", "material", "transform", "radii", "segments"}, "a torus");
  const Vec2 radii = node.has("radii") ? parse_positive_pair(node.at("radii")) : Vec2(1.0f, 0.4f);
  const auto seg = node.has("segments") ? parse_segments(node.at("segments"), 3, 3) : std::array<int, 2>{64, 32};
  count_triangles(parse, node, grid_triangles(seg));
  return make_torus(radii.x, radii.y, seg[0], seg[1]);
}

std::uint32_t default_material(SceneParse& parse) {
  if (!parse.default_material) {
    Material m;  // OpenGL's glMaterial defaults
    m.name = "default";
    parse.default_material = static_cast<std::uint32_t>(parse.scene.materials.size());
    parse.scene.materials.push_back(std::move(m));
  }
  return *parse.default_material;
}

std::uint32_t named_material(const JsonNode& node, const SceneParse& parse) {
  const std::string name = node.string();
  const auto it = parse.material_index.find(name);
  if (it != parse.material_index.end()) return it->second;
  std::vector<std::string_view> names;
  for (const auto& [n, index] : parse.material_index) names.push_back(n);
  node.fail(names.empty() ? fmt::format("unknown material \"{}\" (the file defines no materials)", name)
                          : fmt::format("unknown material \"{}\" (expected one of {})", name, join(names)));
}

const SceneParse::LoadedModel& load_mesh_file(const JsonNode& node, SceneParse& parse) {
  const std::string written = node.string();
  const std::string path = resolve_path(parse.base_dir, written);
  if (auto it = parse.models.find(path); it != parse.models.end()) return it->second;

  if (!is_model_file(path))
    node.fail(fmt::format("expected a mesh file (.obj, .gltf, .glb, .stl, .ply), got \"{}\"", written));
  if (!std::filesystem::is_regular_file(path)) node.fail(fmt::format("mesh file \"{}\" not found", path));

  ModelData model = load_model(path);
  SceneParse::LoadedModel loaded;
  loaded.z_up = model.z_up;
  const std::uint32_t first_material = adopt_model_materials(parse.scene, model, path);
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    loaded.meshes.push_back(static_cast<std::uint32_t>(parse.scene.meshes.size()));
    loaded.materials.push_back(first_material + model.mesh_materials[i]);
    parse.scene.meshes.push_back(std::move(model.meshes[i]));
  }
  for (std::string& w : model.warnings) parse.scene.warnings.push_back(std::move(w));
  parse.scene.sources.push_back(path);
  return parse.models.emplace(path, std::move(loaded)).first->second;
}

}  // namespace

Mat4 parse_transform(const JsonNode& node) {
  node.expect_object({"translate", "rotate", "scale", "matrix"}, "a transform");
  if (auto v = node.find("matrix")) {
    if (node.has("translate") || node.has("rotate") || node.has("scale"))
      v->fail("expected either \"matrix\" or translate/rotate/scale, not both");
    const std::vector<float> e = v->numbers(16);
    Mat4 m;
    for (int column = 0; column < 4; ++column)
      for (int row = 0; row < 4; ++row) m[column][row] = e[static_cast<std::size_t>(4 * column + row)];
    // Normals need the inverse transpose of the 3×3, and bounds a plain w = 1: an affine, invertible map.
    if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
      v->fail("expected an affine matrix (column-major, last row 0, 0, 0, 1)");
    if (glm::determinant(Mat3(m)) == 0.0f) v->fail("expected an invertible matrix");
    return m;
  }
  Mat4 t(1.0f), r(1.0f), s(1.0f);
  if (auto v = node.find("translate")) t = translate(v->vec3());
  if (auto v = node.find("rotate")) {
    const Vec4 a = v->vec4();
    if (Vec3(a.y, a.z, a.w) == Vec3(0.0f)) v->fail("expected [angle in degrees, axis x, y, z] with a non-zero axis");
    r = rotate(a.x, Vec3(a.y, a.z, a.w));
  }
  if (auto v = node.find("scale")) {
    const Vec3 f = v->vec3();
    if (f.x == 0.0f || f.y == 0.0f || f.z == 0.0f) v->fail("expected non-zero scale factors");
    s = scale(f);
  }
  return t * r * s;
}

void parse_objects(const JsonNode& node, SceneParse& parse) {
  for (const JsonNode& object : node.elements()) {
    if (!object.is_object()) object.fail("expected an object with a \"mesh\" or a \"primitive\"");
    const bool is_mesh = object.has("mesh"), is_primitive = object.has("primitive");
    if (is_mesh == is_primitive)
      object.fail(is_mesh ? "expected a \"mesh\" or a \"primitive\", not both" : "expected a \"mesh\" or a \"primitive\"");

    std::optional<std::uint32_t> material;
    Mat4 transform(1.0f);
    if (is_mesh) object.expect_object({"mesh", "material", "transform", "up"}, "a mesh object");
    // The primitive's own keys are checked by parse_primitive.
    if (auto v = object.find("material")) material = named_material(*v, parse);
    if (auto v = object.find("transform")) transform = parse_transform(*v);

    if (is_primitive) {
      Mesh mesh = parse_primitive(object, parse);
      parse.scene.objects.push_back(
          Object{static_cast<std::uint32_t>(parse.scene.meshes.size()), material ? *material : default_material(parse), transform});
      parse.scene.meshes.push_back(std::move(mesh));
      continue;
    }
    // A mesh file keeps its own materials unless the object names one, and is turned so that its up
    // axis (the format's, or "up") becomes +Y before the transform: P′ = T·R·S·turn·P.
    const SceneParse::LoadedModel& model = load_mesh_file(object.at("mesh"), parse);
    std::optional<UpAxis> up;
    if (auto v = object.find("up")) up = up_axis_named(v->one_of({"y", "z"}));
    transform = transform * up_axis_turn(up.value_or(model.z_up ? UpAxis::z : UpAxis::y));
    std::uint64_t placed = 0;
    for (std::uint32_t m : model.meshes) placed += parse.scene.meshes[m].triangle_count();
    count_triangles(parse, object, placed);
    for (std::size_t i = 0; i < model.meshes.size(); ++i)
      parse.scene.objects.push_back(Object{model.meshes[i], material ? *material : model.materials[i], transform});
  }
}

}  // namespace shadelab::json
