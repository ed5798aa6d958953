// src/scene/gltf_loader.cpp — glTF 2.0 (.gltf with its buffers and images, .glb) via tinygltf.
//
// Owns the walk over the scene's node hierarchy: local matrices (matrix, or T·R·S; column-major)
// compose parent × child, and each primitive becomes one Mesh **in world space** — the node's matrix
// is baked into the positions, its inverse transpose into the normals, and a mirroring matrix
// (det < 0) reverses the winding so counter-clockwise stays the front (glTF 2.0 §3.7.4). A mesh
// instanced by several nodes is baked once per node. Cameras and KHR_lights_punctual lights take
// their node's world placement: the origin, looking down −Z with +Y up.
//
// Light units (KHR_lights_punctual gives candela for point and spot lights, lux for directional):
// we read 1 cd as a radiant intensity of 1 W/sr, so a point light's power is Φ = 4π·I, and 1 lx as an
// irradiance of 1 W/m². The photometric factor (683 lm/W at 555 nm) is left out on purpose: with it,
// every file's lights would be ~700× too dim for an image encoded without an exposure from a light
// meter. Files disagree about units anyway (Blender writes watts-derived values), so scene_from_model
// rescales a file's lights that would leave the model black or white (light_model_scene).
// Spot cones: cutoff = outerConeAngle, and an exponent giving half intensity halfway between the
// inner and outer angles (our spot falls off as cosᵉ α; glTF's blends from inner to outer). `range`
// is ignored (inverse-square everywhere).
//
// glTF 1.0 files and Draco-compressed meshes, which tinygltf cannot read, go to assimp instead.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <fstream>
#include <unordered_set>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/gltf_accessors.hpp"
#include "scene/model_loaders.hpp"
#include "shadelab/core/error.hpp"
#include "shadelab/core/input.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/core/transform.hpp"

namespace shadelab::detail {
namespace {

using DMat4 = glm::dmat4;

// Depth of a sane node hierarchy; deeper is a cycle tinygltf let through or a hostile file.
constexpr int kMaxDepth = 256;

std::string read_head(const std::string& path, std::size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string s(bytes, '\0');
  in.read(s.data(), static_cast<std::streamsize>(bytes));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

// Which files tinygltf cannot read: glTF 1.0 (a .glb with container version 1, or "version": "1.x").
bool is_gltf1(const std::string& path, bool binary) {
  const std::string head = read_head(path, binary ? 8 : 1 << 16);
  if (binary) return head.size() >= 8 && head.compare(0, 4, "glTF") == 0 && head[4] == 1 && head[5] == 0;
  const std::size_t asset = head.find("\"asset\"");
  if (asset == std::string::npos) return false;
  const std::size_t version = head.find("\"version\"", asset);
  if (version == std::string::npos) return false;
  const std::size_t quote = head.find('"', head.find(':', version));
  return quote != std::string::npos && quote + 1 < head.size() && head[quote + 1] == '1';
}

bool uses_draco(const std::string& path) {
  return read_head(path, 1 << 20).find("KHR_draco_mesh_compression") != std::string::npos;
}

DMat4 local_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    DMat4 m;
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row) m[col][row] = node.matrix[static_cast<std::size_t>(4 * col + row)];
    return m;
  }
  DMat4 t(1.0), r(1.0), s(1.0);
  if (node.translation.size() == 3) t = glm::translate(DMat4(1.0), glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4) {  // glTF quaternions are (x, y, z, w); glm's constructor takes w first
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    if (glm::length(q) > 0.0) r = glm::mat4_cast(glm::normalize(q));
  }
  if (node.scale.size() == 3) s = glm::scale(DMat4(1.0), glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return t * r * s;
}

// The smallest exponent e with cosᵉ(mid) = ½, mid halfway between the inner and outer cone angles.
float spot_exponent(double inner, double outer) {
  if (!(outer - inner > 1e-4)) return 0.0f;
  const double c = std::cos(0.5 * (inner + outer));
  if (!(c > 0.0 && c < 1.0)) return 0.0f;
  return static_cast<float>(std::clamp(std::log(0.5) / std::log(c), 0.0, 128.0));
}

class Walker {
 public:
  Walker(const tinygltf::Model& model, const std::string& path, ModelData& out) : c_{model, path}, out_(out) {}

  void node(int index, const DMat4& parent, int depth) {
    const tinygltf::Model& m = c_.model;
    if (index < 0 || static_cast<std::size_t>(index) >= m.nodes.size())
      throw InputError(c_.path, "", fmt::format("node {} does not exist (the file has {})", index, m.nodes.size()));
    if (depth > kMaxDepth || on_path_.count(index)) {
      out_.warnings.push_back(fmt::format("{}: node {} is its own ancestor; that branch is left out", c_.path, index));
      return;
    }
    const tinygltf::Node& n = m.nodes[static_cast<std::size_t>(index)];
    const DMat4 world = parent * local_matrix(n);
    on_path_.insert(index);
    if (n.mesh >= 0) mesh(n, n.mesh, world);
    if (n.camera >= 0) camera(n, world);
    if (auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end() && it->second.Has("light"))
      light(it->second.Get("light").GetNumberAsInt(), world);
    if (n.skin >= 0) note_once("skins are not applied: meshes are shown in their bind pose");
    for (int child : n.children) node(child, world, depth + 1);
    on_path_.erase(index);
  }

 // A mesh no node places (a file without nodes): drawn once, where it stands.
  void loose_mesh(int index) { mesh(tinygltf::Node{}, index, DMat4(1.0)); }

 private:
  void note_once(const std::string& what) {
    if (notes_.insert(what).second) out_.warnings.push_back(c_.path + ": " + what);
  }

  void mesh(const tinygltf::Node& n, int index, const DMat4& world) {
    const tinygltf::Model& m = c_.model;
    if (static_cast<std::size_t>(index) >= m.meshes.size())
      throw InputError(c_.path, "", fmt::format("node \"{}\" refers to mesh {}, which does not exist", n.name, index));
    const tinygltf::Mesh& gm = m.meshes[static_cast<std::size_t>(index)];
    for (std::size_t p = 0; p < gm.primitives.size(); ++p) {
      const std::string where = fmt::format("meshes[{}].primitives[{}]", index, p);
      Mesh mesh = primitive(gm.primitives[p], where);
      if (mesh.positions.empty()) continue;
      bake(mesh, world);
      const int material = gm.primitives[p].material;
      out_.mesh_materials.push_back(material >= 0 ? static_cast<std::uint32_t>(material) : ~0u);  // ~0: the default
      out_.mesh_names.push_back(fmt::format("{}{}", gm.name.empty() ? fmt::format("mesh {}", index) : gm.name,
                                            gm.primitives.size() > 1 ? fmt::format(" #{}", p) : ""));
      out_.meshes.push_back(std::move(mesh));
    }
  }

  Mesh primitive(const tinygltf::Primitive& prim, const std::string& where) {
    Mesh mesh;
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      note_once("points and lines are not drawn: primitives of mode POINTS or LINES were left out");
      return mesh;
    }
    if (!prim.targets.empty()) note_once("morph targets are not applied: meshes are shown with their base shape");
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end()) {
      out_.warnings.push_back(fmt::format("{}: {}: no POSITION attribute; left out", c_.path, where));
      return mesh;
    }
    const AccessorData p = read_accessor(c_, position->second, where + ".POSITION");
    if (p.components != 3) throw InputError(c_.path, where + ".POSITION", "expected VEC3 positions");
    const std::size_t n = p.count;
    mesh.positions.resize(n);
    for (std::size_t i = 0; i < n; ++i) mesh.positions[i] = Vec3(p.values[3 * i], p.values[3 * i + 1], p.values[3 * i + 2]);

    if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
      const AccessorData a = attribute(it->second, where + ".NORMAL", n, {3});
      mesh.normals.resize(n);
      for (std::size_t i = 0; i < n; ++i) mesh.normals[i] = Vec3(a.values[3 * i], a.values[3 * i + 1], a.values[3 * i + 2]);
    }
    if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
      const AccessorData a = attribute(it->second, where + ".TEXCOORD_0", n, {2});
      mesh.uvs.resize(n);
      // glTF's v runs down the image, ours (OpenGL's, OBJ's) up it.
      for (std::size_t i = 0; i < n; ++i) mesh.uvs[i] = Vec2(a.values[2 * i], 1.0 - a.values[2 * i + 1]);
    }
    if (auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end()) {
      const AccessorData a = attribute(it->second, where + ".COLOR_0", n, {3, 4});
      mesh.colors.resize(n);  // linear already (glTF 2.0 §3.7.2.1); alpha dropped
      const auto k = static_cast<std::size_t>(a.components);
      for (std::size_t i = 0; i < n; ++i) mesh.colors[i] = Vec3(a.values[k * i], a.values[k * i + 1], a.values[k * i + 2]);
    }

    std::vector<std::uint32_t> order;
    if (prim.indices >= 0) {
      order = read_indices(c_, prim.indices, n, where + ".indices");
    } else {
      order.resize(n);
      for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
    }
    mesh.indices = triangle_list(order, mode);
    return mesh;
  }

  AccessorData attribute(int accessor, const std::string& where, std::size_t count, std::initializer_list<int> components) {
    AccessorData a = read_accessor(c_, accessor, where);
    if (std::find(components.begin(), components.end(), a.components) == components.end())
      throw InputError(c_.path, where, fmt::format("expected {} components per element, got {}", *components.begin(), a.components));
    if (a.count != count)
      throw InputError(c_.path, where, fmt::format("has {} elements for {} positions (expected one per vertex)", a.count, count));
    return a;
  }

  static std::vector<std::uint32_t> triangle_list(const std::vector<std::uint32_t>& v, int mode) {
    std::vector<std::uint32_t> out;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      out.assign(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() - v.size() % 3));
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {  // §3.7.2.1: every other triangle swaps two corners
      for (std::size_t i = 0; i + 2 < v.size(); ++i) {
        const bool odd = i % 2 == 1;
        out.insert(out.end(), {v[i], v[i + (odd ? 2 : 1)], v[i + (odd ? 1 : 2)]});
      }
    } else {
      for (std::size_t i = 1; i + 1 < v.size(); ++i) out.insert(out.end(), {v[i], v[i + 1], v[0]});
    }
    return out;
  }

  static void bake(Mesh& mesh, const DMat4& world) {
    const Mat4 m(world);
    if (m == Mat4(1.0f)) return;
    for (Vec3& p : mesh.positions) p = transform_point(m, p);
    if (!mesh.normals.empty()) {
      const glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(world)));
      for (Vec3& n : mesh.normals) n = Vec3(nm * glm::dvec3(n));  // normalised by finish_model
    }
    if (glm::determinant(glm::dmat3(world)) < 0.0)
      for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
  }

  void camera(const tinygltf::Node& n, const DMat4& world) {
    const tinygltf::Model& m = c_.model;
    if (static_cast<std::size_t>(n.camera) >= m.cameras.size()) {
      out_.warnings.push_back(fmt::format("{}: node \"{}\" refers to camera {}, which does not exist", c_.path, n.name, n.camera));
      return;
    }
    const tinygltf::Camera& g = m.cameras[static_cast<std::size_t>(n.camera)];
    ModelCamera mc;
    mc.name = g.name.empty() ? fmt::format("camera {}", n.camera) : g.name;
    Camera& cam = mc.camera;
    cam.eye = Vec3(world * glm::dvec4(0, 0, 0, 1));
    const glm::dvec3 forward(world * glm::dvec4(0, 0, -1, 0)), up(world * glm::dvec4(0, 1, 0, 0));
    cam.target = cam.eye + Vec3(glm::length(forward) > 0.0 ? glm::normalize(forward) : glm::dvec3(0, 0, -1));
    cam.up = glm::length(up) > 0.0 ? Vec3(glm::normalize(up)) : Vec3(0, 1, 0);
    if (g.type == "orthographic") {
      cam.projection_type = Projection::orthographic;
      cam.height = static_cast<float>(2.0 * std::abs(g.orthographic.ymag));
      cam.near = static_cast<float>(g.orthographic.znear);
      cam.far = static_cast<float>(g.orthographic.zfar);
    } else {
      cam.fov_y = static_cast<float>(g.perspective.yfov * 180.0 / kPiD);
      cam.near = static_cast<float>(g.perspective.znear > 0.0 ? g.perspective.znear : 0.01);
      // zfar absent = an infinite projection; ours needs a far plane.
      cam.far = static_cast<float>(g.perspective.zfar > cam.near ? g.perspective.zfar : cam.near * 1e5);
    }
    out_.cameras.push_back(mc);
  }

  void light(int index, const DMat4& world) {
    const tinygltf::Model& m = c_.model;
    if (index < 0 || static_cast<std::size_t>(index) >= m.lights.size()) {
      out_.warnings.push_back(fmt::format("{}: KHR_lights_punctual light {} does not exist; ignored", c_.path, index));
      return;
    }
    const tinygltf::Light& g = m.lights[static_cast<std::size_t>(index)];
    Vec3 color(1.0f);
    if (g.color.size() >= 3) color = glm::max(Vec3(g.color[0], g.color[1], g.color[2]), Vec3(0.0f));
    const float intensity = std::isfinite(g.intensity) ? std::max(static_cast<float>(g.intensity), 0.0f) : 0.0f;
    const Vec3 position(world * glm::dvec4(0, 0, 0, 1));
    const glm::dvec3 d(world * glm::dvec4(0, 0, -1, 0));
    const Vec3 direction = glm::length(d) > 0.0 ? Vec3(glm::normalize(d)) : Vec3(0, 0, -1);
    const float power = 4.0f * kPi * intensity;  // Φ = 4π·I, reading 1 cd as 1 W/sr
    if (g.type == "directional") {
      out_.lights.push_back(Light{DirectionalLight{direction, color, intensity}});
    } else if (g.type == "spot") {
      const double outer = std::clamp(g.spot.outerConeAngle, 0.0, kPiD / 2);
      const double inner = std::clamp(g.spot.innerConeAngle, 0.0, outer);
      out_.lights.push_back(Light{SpotLight{position, direction, power, color, static_cast<float>(outer * 180.0 / kPiD),
                                            spot_exponent(inner, outer)}});
    } else if (g.type == "point") {
      out_.lights.push_back(Light{PointLight{position, power, color}});
    } else {
      out_.warnings.push_back(fmt::format("{}: light {} has unknown type \"{}\"; ignored", c_.path, index, g.type));
    }
  }

  GltfContext c_;
  ModelData& out_;
  std::unordered_set<int> on_path_;
  std::unordered_set<std::string> notes_;
};

// What drawing the node graph would cost, from the counts the file declares, before any of it is done.
// A node graph may be a DAG (a child listed twice, at every level): 40 levels make 2^40 instances from
// 1 KB, so the sums are memoised per node and saturate instead of overflowing.
class InstancingEstimate {
 public:
  explicit InstancingEstimate(const tinygltf::Model& m) : m_(m), nodes_(m.nodes.size()) {}

  struct Cost {
    std::uint64_t visits = 0, triangles = 0, vertices = 0;
  };

  Cost of(int index, int depth = 0) {
    if (index < 0 || static_cast<std::size_t>(index) >= m_.nodes.size() || depth > kMaxDepth) return {};
    Entry& e = nodes_[static_cast<std::size_t>(index)];
    if (e.state == State::done) return e.cost;
    if (e.state == State::visiting) return {};  // a cycle: the walk leaves it out
    e.state = State::visiting;
    const tinygltf::Node& n = m_.nodes[static_cast<std::size_t>(index)];
    Cost c{1, 0, 0};
    if (n.mesh >= 0) add(c, mesh_cost(n.mesh));
    for (int child : n.children) add(c, of(child, depth + 1));
    e.cost = c;
    e.state = State::done;
    return c;
  }

  Cost mesh_cost(int index) const {
    Cost c;
    if (index < 0 || static_cast<std::size_t>(index) >= m_.meshes.size()) return c;
    for (const tinygltf::Primitive& prim : m_.meshes[static_cast<std::size_t>(index)].primitives) {
      const std::uint64_t positions = count_of(prim.attributes.count("POSITION") ? prim.attributes.at("POSITION") : -1);
      const std::uint64_t corners = prim.indices >= 0 ? count_of(prim.indices) : positions;
      c.vertices = saturating_add(c.vertices, positions);
      c.triangles = saturating_add(c.triangles, corners);  // at most one triangle per corner (fans, strips, lists)
    }
    return c;
  }

  static std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }
  static void add(Cost& a, const Cost& b) {
    a.visits = saturating_add(a.visits, b.visits);
    a.triangles = saturating_add(a.triangles, b.triangles);
    a.vertices = saturating_add(a.vertices, b.vertices);
  }

 private:
  enum class State { unseen, visiting, done };
  struct Entry {
    State state = State::unseen;
    Cost cost;
  };
  std::uint64_t count_of(int accessor) const {
    if (accessor < 0 || static_cast<std::size_t>(accessor) >= m_.accessors.size()) return 0;
    return m_.accessors[static_cast<std::size_t>(accessor)].count;
  }
  const tinygltf::Model& m_;
  std::vector<Entry> nodes_;
};

void check_instancing(const tinygltf::Model& model, const std::vector<int>& roots, bool loose_meshes, const std::string& path) {
  InstancingEstimate estimate(model);
  InstancingEstimate::Cost total;
  if (loose_meshes)
    for (std::size_t i = 0; i < model.meshes.size(); ++i) InstancingEstimate::add(total, estimate.mesh_cost(static_cast<int>(i)));
  for (int root : roots) InstancingEstimate::add(total, estimate.of(root));
  const InputLimits limits = input_limits();
  check_budget(path, "the node graph (node instances)", total.visits, limits.instances, "--max-instances");
  check_budget(path, "the meshes as instanced (triangles, at most)", total.triangles, limits.triangles, "--max-triangles");
  check_budget(path, "the meshes as instanced (vertices)", total.vertices, limits.vertices, "--max-vertices");
}

// File access for tinygltf (its buffers and images): regular files only, read with a bound. Its own
// FileExists opens the file to see, which waits for ever on a FIFO; a stat does not.
bool file_exists(const std::string& path, void*) {
  struct stat status {};
  return ::stat(path.c_str(), &status) == 0;
}

// The first refusal is kept whole, to be thrown as it is once tinygltf gives up (its own message would
// wrap it in two copies of the path).
bool read_whole_file(std::vector<unsigned char>* out, std::string* error, const std::string& path, void* user) {
  try {
    const std::string bytes = read_input_file(path);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const InputError& e) {
    auto* first = static_cast<std::optional<InputError>*>(user);
    if (!*first) first->emplace(e);
    if (error) *error += std::string(e.what()) + "\n";
    return false;
  }
}

// Images inside the file: the header's size is checked against the budget before tinygltf decodes.
// External images are decoded by the project itself, from their path (gltf_materials.cpp), with the same check.
bool load_image_data(tinygltf::Image* image, int index, std::string* error, std::string* warning, int width, int height,
                     const unsigned char* bytes, int size, void* user) {
  int w = 0, h = 0;
  if (size > 0 && encoded_image_size(bytes, static_cast<std::size_t>(size), w, h)) {
    const std::uint64_t pixels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
    const std::uint64_t limit = input_limits().texture_pixels;
    if (pixels > limit) {
      if (error)
        *error += fmt::format("images[{}] is {}x{}, over the limit of {} pixels (raise it with --max-texture-pixels)\n", index,
                              w, h, limit);
      return false;
    }
  }
  return tinygltf::LoadImageData(image, index, error, warning, width, height, bytes, size, user);
}

// The nodes to draw: the default scene, else scene 0, else (no scenes) every node nobody parents.
std::vector<int> root_nodes(const tinygltf::Model& m, const std::string& path, ModelData& out) {
  if (!m.scenes.empty()) {
    std::size_t s = m.defaultScene >= 0 && static_cast<std::size_t>(m.defaultScene) < m.scenes.size()
                        ? static_cast<std::size_t>(m.defaultScene) : 0;
    if (m.scenes[s].nodes.empty()) throw InputError(path, fmt::format("scenes[{}]", s), "the scene has no nodes (nothing to show)");
    return m.scenes[s].nodes;
  }
  std::vector<bool> is_child(m.nodes.size());
  for (const tinygltf::Node& n : m.nodes)
    for (int child : n.children)
      if (child >= 0 && static_cast<std::size_t>(child) < m.nodes.size()) is_child[static_cast<std::size_t>(child)] = true;
  std::vector<int> roots;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (!is_child[i]) roots.push_back(static_cast<int>(i));
  out.warnings.push_back(fmt::format("{}: the file has no scene; showing all {} root nodes", path, roots.size()));
  return roots;
}

// tinygltf's messages: several lines, the first the one that matters.
std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line.empty() ? "cannot parse the file" : line;
}

}  // namespace

ModelData load_gltf(const std::string& path) {
  const bool binary = lower_extension(path) == ".glb";
  if (is_gltf1(path, binary)) {
    if (binary) throw InputError(path, "", "glTF 1.0 binary files are not supported (expected glTF 2.0, or a glTF 1.0 .gltf)");
    return load_with_assimp(path, "glTF 1.0, read with assimp");
  }

  check_input_file(path);
  std::optional<InputError> refused;  // a buffer or image file read_whole_file refused
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(tinygltf::FsCallbacks{&file_exists, &tinygltf::ExpandFilePath, &read_whole_file,
                                              &tinygltf::WriteWholeFile, &refused});
  loader.SetImageLoader(&load_image_data, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                         : loader.LoadASCIIFromFile(&model, &error, &warning, path);
  if (!ok) {
    if (refused) throw *refused;
    if (uses_draco(path)) return load_with_assimp(path, "Draco-compressed, read with assimp");
    throw InputError(path, "", "invalid glTF: " + first_line(error.empty() ? warning : error));
  }
  ModelData out;
  for (std::size_t start = 0; start < warning.size();) {
    const std::size_t end = std::min(warning.find('\n', start), warning.size());
    if (end > start) out.warnings.push_back(path + ": " + warning.substr(start, end - start));
    start = end + 1;
  }
  for (const std::string& ext : model.extensionsRequired)
    if (ext != "KHR_lights_punctual" && ext != "KHR_materials_pbrSpecularGlossiness" && ext != "KHR_materials_unlit" &&
        ext != "KHR_texture_transform" && ext != "KHR_materials_emissive_strength")
      out.warnings.push_back(fmt::format("{}: required extension {} is not supported; the picture may be wrong", path, ext));

  convert_gltf_materials(GltfContext{model, path}, out);
  Walker walker(model, path, out);
  if (model.scenes.empty() && model.nodes.empty()) {
    if (!model.meshes.empty())
      out.warnings.push_back(fmt::format("{}: the file has no nodes; showing its {} meshes untransformed", path, model.meshes.size()));
    check_instancing(model, {}, true, path);
    for (std::size_t i = 0; i < model.meshes.size(); ++i) walker.loose_mesh(static_cast<int>(i));
  } else {
    const std::vector<int> roots = root_nodes(model, path, out);
    check_instancing(model, roots, false, path);
    for (int root : roots) walker.node(root, DMat4(1.0), 0);
  }
  return out;
}

}  // namespace shadelab::detail
