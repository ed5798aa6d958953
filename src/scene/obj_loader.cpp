// src/scene/obj_loader.cpp — Wavefront .obj models with their .mtl materials (via tinyobjloader).
//
// tinyobj gives one index triple (position, uv, normal) per face corner; we weld equal triples into
// one vertex and split the faces into one Mesh per (object or group, material), since a Mesh carries
// one material. tinyobj triangulates n-gons and resolves negative (relative) indices. A plain file
// (v/vt/vn/triangles only) is read on every core by parse_plain_obj into the same structures. Normals the file
// lacks are left zero here: finish_model gives them crease-angle smooth normals (60°).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string_view>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/input.hpp"
#include "scene/model_loaders.hpp"
#include "scene/obj_fast_parse.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/scene/load.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r.") != std::string::npos) lines.push_back(line);
  return lines;
}

// "line N" where tinyobj's message names one ("... (line 12.)"), for InputError's `where`. A plain scan:
// the message may quote a file name of any length, and a regular expression would recurse per character.
std::string line_of(std::string_view message) {
  for (std::size_t at = message.find("line"); at != std::string_view::npos; at = message.find("line", at + 1)) {
    std::size_t digits = at + 4;
    if (digits < message.size() && message[digits] == ':') ++digits;
    while (digits < message.size() && message[digits] == ' ') ++digits;
    std::size_t end = digits;
    while (end < message.size() && end - digits < 12 && std::isdigit(static_cast<unsigned char>(message[end]))) ++end;
    if (end > digits) return "line " + std::string(message.substr(digits, end - digits));
  }
  return {};
}

// tinyobj's own warnings for faces that name vertices the file does not have: its messages begin so
// ("Vertex indices out of bounds (line N.)", "Face with invalid vertex index found."); a material file
// name that happens to contain the same words is not one of them.
bool is_bad_index_warning(std::string_view w) {
  for (std::string_view start : {"Vertex indices out of bounds", "Vertex normal indices out of bounds",
                                 "Vertex texcoord indices out of bounds", "Face with invalid vertex index"})
    if (w.substr(0, start.size()) == start) return true;
  return false;
}

// The .mtl files a model names, read as every input is (regular files only, with a bound): tinyobj's
// own reader would open a FIFO and wait on it for ever.
class MaterialFiles : public tinyobj::MaterialReader {
 public:
  explicit MaterialFiles(std::filesystem::path folder) : folder_(std::move(folder)) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials, std::map<std::string, int>* ids,
                  std::string* warning, std::string* error) override {
    const std::filesystem::path file = folder_ / name;
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
      if (warning) *warning += "Material file [ " + name + " ] not found\n";
      return false;
    }
    std::istringstream text(read_input_file(file.string()));
    tinyobj::LoadMtl(ids, materials, &text, warning, error);
    return true;
  }

 private:
  std::filesystem::path folder_;
};

// Triangulating an n-gon costs tinyobj O(n²) or worse: a face with more corners than the budget is
// refused before parsing, with its line; so is an index past 32 bits, which tinyobj would wrap round to a
// valid vertex. One pass over the text reading the words of `f` lines.
void check_face_sizes(const std::string& path, std::string_view text, std::uint64_t max_corners) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size();) {
    std::size_t end = text.find('\n', i);
    if (end == std::string_view::npos) end = text.size();
    std::size_t k = i;
    while (k < end && (text[k] == ' ' || text[k] == '\t')) ++k;
    if (k + 1 < end && text[k] == 'f' && (text[k + 1] == ' ' || text[k + 1] == '\t')) {
      std::uint64_t corners = 0;
      bool in_word = false;
      std::uint64_t number = 0;  // the run of digits being read (an index of a corner)
      for (std::size_t c = k + 1; c <= end; ++c) {
        const char ch = c < end ? text[c] : ' ';
        if (ch >= '0' && ch <= '9') {
          number = std::min<std::uint64_t>(number * 10 + static_cast<std::uint64_t>(ch - '0'), std::uint64_t{1} << 40);
        } else {
          // tinyobj reads indices into an int and would wrap 4294967299 round to vertex 3.
          if (number > 2147483647u)
            throw InputError(path, "line " + std::to_string(line),
                             "a face index does not fit 32 bits (expected an index of a vertex the file has)");
          number = 0;
        }
        const bool blank = ch == ' ' || ch == '\t' || ch == '\r';
        if (!blank && !in_word) ++corners;
        in_word = !blank;
      }
      if (corners > max_corners)
        throw InputError(path, "line " + std::to_string(line),
                         fmt::format("a face with {} corners, over the limit of {} (raise it with --max-polygon-corners)",
                                     corners, max_corners));
    }
    i = end + 1;
    ++line;
  }
}

// The folder the .mtl lies in: tinyobj searches the .obj's folder for the `mtllib` name, which may
// itself have folders in it; texture paths in the .mtl are relative to the .mtl. The name is the
// word after the first line whose first word is `mtllib` (one pass over the text, no line copies).
fs::path mtl_folder(const std::string& obj_path, std::string_view text) {
  const fs::path obj_dir = fs::path(obj_path).parent_path();
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  for (std::size_t at = text.find("mtllib"); at != std::string_view::npos; at = text.find("mtllib", at + 1)) {
    std::size_t start = at;
    while (start > 0 && blank(text[start - 1])) --start;
    if (start > 0 && text[start - 1] != '\n') continue;  // not the line's first word
    std::size_t name = at + 6;
    if (name < text.size() && !blank(text[name])) continue;  // a longer word, such as "mtllibs"
    while (name < text.size() && blank(text[name])) ++name;
    std::size_t end = name;
    while (end < text.size() && !blank(text[end]) && text[end] != '\n') ++end;
    if (end > name) return (obj_dir / fs::path(std::string(text.substr(name, end - name)))).parent_path();
  }
  return obj_dir;
}

Vec3 mtl_color(const tinyobj::real_t c[3], const std::string& what, const std::string& material,
               std::vector<std::string>& warnings, Vec3 fallback) {
  const Vec3 v(c[0], c[1], c[2]);
  if (!is_finite(v)) {
    warnings.push_back(fmt::format("material \"{}\": {} is not finite; using the default", material, what));
    return fallback;
  }
  return glm::max(v, Vec3(0.0f));
}

std::string texture_path(const fs::path& folder, const std::string& name) {
  if (name.empty()) return {};
  const fs::path p(name);
  return (p.is_absolute() ? p : folder / p).lexically_normal().string();
}

Material convert_material(const tinyobj::material_t& m, const fs::path& folder, std::vector<std::string>& warnings) {
  const SurfaceMaterial defaults;
  Material material;
  material.name = m.name;
  SurfaceMaterial& s = material.front;
  s.ambient = mtl_color(m.ambient, "Ka", m.name, warnings, defaults.ambient);
  s.diffuse = mtl_color(m.diffuse, "Kd", m.name, warnings, defaults.diffuse);
  s.specular = mtl_color(m.specular, "Ks", m.name, warnings, defaults.specular);
  s.emission = mtl_color(m.emission, "Ke", m.name, warnings, defaults.emission);
  s.shininess = std::isfinite(m.shininess) ? std::clamp(static_cast<float>(m.shininess), 0.0f, 10000.0f) : 0.0f;
  s.diffuse_map = texture_path(folder, m.diffuse_texname);
  s.bump_map = texture_path(folder, m.bump_texname);
  if (!s.bump_map.empty() && std::isfinite(m.bump_texopt.bump_multiplier)) s.bump_scale = m.bump_texopt.bump_multiplier;
  s.normal_map = texture_path(folder, m.normal_texname);
  material.back = material.front;
  return material;
}

// The faces of one material, welded as they arrive.
struct MeshBuilder {
  Mesh mesh;
  std::string name;
  std::uint32_t id = 0;  // the order of creation
  bool any_uv = false;
};

// Welding: one vertex per distinct (position, uv, normal) triple within one mesh. The vertices made
// from a position are chained, newest first (a position seldom has more than a few), which finds a
// triple without hashing or a tree: first_of[position] → vertex → next → ...
class Welder {
 public:
  explicit Welder(std::size_t position_count) : first_of_(position_count, kNone) {}

  // The vertex of `builder` made from this triple, or kNone.
  std::uint32_t find(std::uint32_t builder, const tinyobj::index_t& idx) const {
    for (std::uint32_t k = first_of_[static_cast<std::size_t>(idx.vertex_index)]; k != kNone; k = made_[k].next) {
      const Made& m = made_[k];
      if (m.builder == builder && m.uv == idx.texcoord_index && m.normal == idx.normal_index) return m.vertex;
    }
    return kNone;
  }
  void add(std::uint32_t builder, const tinyobj::index_t& idx, std::uint32_t vertex) {
    std::uint32_t& first = first_of_[static_cast<std::size_t>(idx.vertex_index)];
    made_.push_back(Made{builder, idx.texcoord_index, idx.normal_index, vertex, first});
    first = static_cast<std::uint32_t>(made_.size() - 1);
  }

  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

 private:
  struct Made {
    std::uint32_t builder;
    int uv, normal;
    std::uint32_t vertex, next;
  };
  std::vector<std::uint32_t> first_of_;
  std::vector<Made> made_;
};

// tinyobj reads bytes; a UTF-16 file would come out as an empty or garbled model.
void check_encoding(const std::string& path, std::string_view text) {
  if (text.size() >= 2 && ((text[0] == '\xFE' && text[1] == '\xFF') || (text[0] == '\xFF' && text[1] == '\xFE')))
    throw InputError(path, "", "the file is UTF-16 encoded (expected ASCII or UTF-8 text)");
}

// tinyobj fills colours with white where a `v` line has none: keep them only if some vertex has one.
bool has_vertex_colors(const tinyobj::attrib_t& attrib) {
  return std::any_of(attrib.colors.begin(), attrib.colors.end(), [](tinyobj::real_t c) { return c != 1.0f; });
}

// What tinyobj::LoadObj fills in.
struct TinyobjResult {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
};

}  // namespace

namespace detail {

ModelData load_obj(const std::string& path) {
  const std::string file_text = read_input_file(path);
  const std::string_view text = file_text;
  check_encoding(path, text);
  // A plain file (one mesh of v/vt/vn/triangle lines) is read on every core; any other by tinyobj.
  tinyobj::attrib_t plain_attrib;
  std::vector<tinyobj::shape_t> plain_shapes(1);
  const bool plain = parse_plain_obj(text, 0, plain_attrib, plain_shapes.front());
  TinyobjResult reader;
  ModelData model;
  if (!plain) {
    check_face_sizes(path, text, input_limits().polygon_corners);
    fs::path folder = fs::path(path).parent_path();
    if (folder.empty()) folder = ".";
    MaterialFiles material_files(folder);
    std::istringstream stream(file_text);
    if (!tinyobj::LoadObj(&reader.attrib, &reader.shapes, &reader.materials, &reader.warning, &reader.error, &stream,
                          &material_files, /*triangulate=*/true, /*default_vcols_fallback=*/true)) {
      const std::vector<std::string> errors = split_lines(reader.error);
      const std::string what = errors.empty() ? "cannot parse the file" : errors.front();
      throw InputError(path, line_of(what), "invalid OBJ: " + what);
    }

    // tinyobj drops faces with indices out of range and only warns: for us that is a broken file.
    for (const std::string& w : split_lines(reader.warning))
      if (is_bad_index_warning(w))
        throw InputError(path, line_of(w), "a face refers to a vertex that does not exist (expected valid indices)");

    // A missing or broken .mtl does not stop a model: tinyobj reports it and uses no material.
    for (const std::string& w : split_lines(reader.warning)) model.warnings.push_back(fmt::format("{}: {}", path, w));
    for (const std::string& e : split_lines(reader.error)) model.warnings.push_back(fmt::format("{}: {}", path, e));

    if (!reader.materials.empty()) {
      const fs::path folder = mtl_folder(path, text);
      for (const tinyobj::material_t& m : reader.materials) {
        model.materials.push_back(convert_material(m, folder, model.warnings));
        for (const std::string* map : {&model.materials.back().front.diffuse_map, &model.materials.back().front.bump_map,
                                       &model.materials.back().front.normal_map})
          if (!map->empty() && std::find(model.textures.begin(), model.textures.end(), *map) == model.textures.end())
            model.textures.push_back(*map);
      }
    }
  }

  const tinyobj::attrib_t& attrib = plain ? plain_attrib : reader.attrib;
  const std::vector<tinyobj::shape_t>& shapes = plain ? plain_shapes : reader.shapes;
  const int position_count = static_cast<int>(attrib.vertices.size() / 3);
  const int normal_count = static_cast<int>(attrib.normals.size() / 3);
  const int uv_count = static_cast<int>(attrib.texcoords.size() / 2);
  const int material_count = static_cast<int>(model.materials.size());
  const bool colors = has_vertex_colors(attrib) && attrib.colors.size() == attrib.vertices.size();

  // Faces without a (known) material get index material_count: finish_model gives them a default one.
  std::map<std::pair<std::size_t, int>, MeshBuilder> builders;
  Welder welder(static_cast<std::size_t>(position_count));
  MeshBuilder* last = nullptr;  // consecutive faces mostly share a builder: skip the map for them
  std::pair<std::size_t, int> last_key{0, 0};
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    const tinyobj::shape_t& shape = shapes[s];
    std::size_t corner = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t n = shape.mesh.num_face_vertices[f];
      if (n != 3) {  // triangulation is on, so only a degenerate face is left like this
        corner += n;
        continue;
      }
      int material = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
      if (material < 0 || material >= material_count) material = material_count;
      const std::pair<std::size_t, int> key{s, material};
      if (!last || key != last_key) {
        const auto [it, created] = builders.try_emplace(key);
        if (created) {
          it->second.id = static_cast<std::uint32_t>(builders.size() - 1);
          if (builders.size() == 1) {  // most files are one mesh: room for all of it, no regrowing
            Mesh& m = it->second.mesh;
            for (auto* v : {&m.positions, &m.normals}) v->reserve(static_cast<std::size_t>(position_count));
            m.uvs.reserve(static_cast<std::size_t>(position_count));
            m.indices.reserve(shape.mesh.indices.size());
          }
        }
        last = &it->second;
        last_key = key;
      }
      MeshBuilder& b = *last;
      if (b.name.empty())
        b.name = (shape.name.empty() ? std::string("(unnamed)") : shape.name) +
                 (material < material_count ? " / " + model.materials[static_cast<std::size_t>(material)].name : "");
      for (std::size_t k = 0; k < 3; ++k, ++corner) {
        const tinyobj::index_t idx = shape.mesh.indices[corner];
        if (idx.vertex_index < 0 || idx.vertex_index >= position_count)
          throw InputError(path, "", fmt::format("face in \"{}\" refers to vertex {}, but the file has {} (expected valid indices)",
                                                  shape.name, idx.vertex_index + 1, position_count));
        if (idx.normal_index >= normal_count || idx.texcoord_index >= uv_count)
          throw InputError(path, "", fmt::format("face in \"{}\" refers to a normal or texture coordinate the file does not have",
                                                  shape.name));
        std::uint32_t vertex = welder.find(b.id, idx);
        if (vertex == Welder::kNone) {
          vertex = static_cast<std::uint32_t>(b.mesh.positions.size());
          welder.add(b.id, idx, vertex);
          const auto* p = &attrib.vertices[3 * static_cast<std::size_t>(idx.vertex_index)];
          const Vec3 position(p[0], p[1], p[2]);
          if (!is_finite(position))
            throw InputError(path, "", fmt::format("vertex {} is not finite (expected finite coordinates)", idx.vertex_index + 1));
          b.mesh.positions.push_back(position);
          Vec3 normal(0.0f);
          if (idx.normal_index >= 0) {
            const auto* q = &attrib.normals[3 * static_cast<std::size_t>(idx.normal_index)];
            normal = Vec3(q[0], q[1], q[2]);
          }
          b.mesh.normals.push_back(normal);  // zero where the file has none: finish_model fills it in
          if (colors) {
            const auto* c = &attrib.colors[3 * static_cast<std::size_t>(idx.vertex_index)];
            // Written by hand or by tools as display values: decoded from sRGB, like PLY colours.
            b.mesh.colors.push_back(Vec3(srgb_to_linear(c[0]), srgb_to_linear(c[1]), srgb_to_linear(c[2])));
          }
          Vec2 uv(0.0f);
          if (idx.texcoord_index >= 0) {
            const auto* t = &attrib.texcoords[2 * static_cast<std::size_t>(idx.texcoord_index)];
            uv = Vec2(t[0], t[1]);
            if (std::isfinite(uv.x) && std::isfinite(uv.y)) b.any_uv = true;
            else uv = Vec2(0.0f);
          }
          b.mesh.uvs.push_back(uv);
        }
        b.mesh.indices.push_back(vertex);
      }
    }
  }
  if (builders.empty()) throw InputError(path, "", "the model has no triangles (expected faces: f lines)");

  for (auto& [key, b] : builders) {
    if (!b.any_uv) b.mesh.uvs.clear();
    model.meshes.push_back(std::move(b.mesh));
    model.mesh_materials.push_back(static_cast<std::uint32_t>(key.second));
    model.mesh_names.push_back(std::move(b.name));
  }
  return model;
}

}  // namespace detail
}  // namespace shadelab
