// src/tools/bake.cpp — vertex light with adaptive edge splits, and its PLY and GLB writers.
#include "shadelab/tools/bake.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <unordered_map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "shadelab/core/error.hpp"
#include "shadelab/core/parallel.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/ray/visibility.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/shading/lighting.hpp"

namespace shadelab {
namespace {

// A triangle being refined: its corners (output vertices) and their barycentrics in world triangle t.
struct Piece {
  std::uint32_t corner[3]{};
  Vec3 barycentric[3]{};
  std::uint32_t triangle = 0;
  int depth = 0;
};

struct Baker {
  const Scene& scene;
  const WorldGeometry& world;
  const BakeOptions& options;
  ShadingContext context;
  std::vector<ShadingLight> lights;
  Mesh mesh;
  std::size_t shadow_rays = 0;
  // Where each output vertex lies: its world triangle and barycentrics (for the indirect light).
  std::vector<std::uint32_t> vertex_triangle;
  std::vector<Vec3> vertex_barycentric;
  // Per edge (a, b) with a < b: its midpoint's vertex, made when the edge is first looked at.
  std::unordered_map<std::uint64_t, std::uint32_t> midpoints;

  // shade_side() with ρs = 0 at barycentrics b of world triangle t.
  Vec3 light_at(std::size_t t, Vec3 b) {
    const Material& material = scene.materials[world.triangle_material[t]];
    const Vec3 p = world.position_at(t, b), n = world.normal_at(t, b);
    SurfaceColours colours = colours_of(material.front);
    const Vec3 c = world.color_at(t, b);
    colours.ambient *= c;
    colours.diffuse *= c;
    colours.specular = Vec3(0.0f);
    std::vector<float> visibility;
    if (options.shadows && !lights.empty()) {
      visibility.assign(lights.size(), 1.0f);
      const ShadowOrigin origin = smooth_shadow_origin(world, t, b, world.geometric_normals[t]);
      shadow_rays += light_visibility(world, origin, hit_magnitude(world, t, p), p, &n, lights, visibility);
    }
    return shade_side(context, p, n, colours, visibility);
  }

  std::uint32_t add_vertex(std::size_t t, Vec3 b) {
    mesh.positions.push_back(world.position_at(t, b));
    mesh.normals.push_back(world.normal_at(t, b));
    mesh.colors.push_back(light_at(t, b));
    vertex_triangle.push_back(static_cast<std::uint32_t>(t));
    vertex_barycentric.push_back(b);
    return static_cast<std::uint32_t>(mesh.positions.size() - 1);
  }

  std::uint32_t midpoint(const Piece& piece, int i, int j) {
    const std::uint32_t a = piece.corner[i], b = piece.corner[j];
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    if (auto it = midpoints.find(key); it != midpoints.end()) return it->second;
    const std::uint32_t m = add_vertex(piece.triangle, 0.5f * (piece.barycentric[i] + piece.barycentric[j]));
    midpoints.emplace(key, m);
    return m;
  }

  // |L(M) − (L(a) + L(b))/2| > tolerance in some channel.
  bool too_curved(std::uint32_t a, std::uint32_t b, std::uint32_t m) const {
    const Vec3 error = glm::abs(mesh.colors[m] - 0.5f * (mesh.colors[a] + mesh.colors[b]));
    return std::max({error.r, error.g, error.b}) > options.tolerance;
  }

  // Drops the vertices no triangle uses: midpoints of edges that were looked at but not split, and input
  // vertices of no triangle.
  void keep_used_vertices() {
    std::vector<std::uint32_t> remap(mesh.positions.size(), ~0u);
    for (std::uint32_t v : mesh.indices) remap[v] = 0;
    Mesh kept;
    std::vector<std::uint32_t> triangles;
    std::vector<Vec3> barycentrics;
    for (std::size_t v = 0; v < remap.size(); ++v) {
      if (remap[v] == ~0u) continue;
      remap[v] = static_cast<std::uint32_t>(kept.positions.size());
      kept.positions.push_back(mesh.positions[v]);
      kept.normals.push_back(mesh.normals[v]);
      kept.colors.push_back(mesh.colors[v]);
      triangles.push_back(vertex_triangle[v]);
      barycentrics.push_back(vertex_barycentric[v]);
    }
    for (std::uint32_t v : mesh.indices) kept.indices.push_back(remap[v]);
    mesh = std::move(kept);
    vertex_triangle = std::move(triangles);
    vertex_barycentric = std::move(barycentrics);
  }

  void refine(const Piece& root, std::size_t& cut) {
    std::vector<Piece> stack{root};
    while (!stack.empty()) {
      const Piece piece = stack.back();
      stack.pop_back();
      const std::size_t pending = mesh.indices.size() / 3 + stack.size() + 1;
      if (piece.depth < options.max_depth && pending + 3 <= options.max_triangles) {
        const std::uint32_t ab = midpoint(piece, 0, 1), bc = midpoint(piece, 1, 2), ca = midpoint(piece, 2, 0);
        const std::uint32_t a = piece.corner[0], b = piece.corner[1], c = piece.corner[2];
        if (too_curved(a, b, ab) || too_curved(b, c, bc) || too_curved(c, a, ca)) {
          ++cut;
          const Vec3 ba = piece.barycentric[0], bb = piece.barycentric[1], bcn = piece.barycentric[2];
          const Vec3 mab = 0.5f * (ba + bb), mbc = 0.5f * (bb + bcn), mca = 0.5f * (bcn + ba);
          const int d = piece.depth + 1;
          stack.push_back(Piece{{a, ab, ca}, {ba, mab, mca}, piece.triangle, d});
          stack.push_back(Piece{{ab, b, bc}, {mab, bb, mbc}, piece.triangle, d});
          stack.push_back(Piece{{ca, bc, c}, {mca, mbc, bcn}, piece.triangle, d});
          stack.push_back(Piece{{ab, bc, ca}, {mab, mbc, mca}, piece.triangle, d});
          continue;
        }
      }
      for (std::uint32_t v : piece.corner) mesh.indices.push_back(v);
    }
  }
};

void append(std::string& bytes, const void* data, std::size_t size) {
  bytes.append(static_cast<const char*>(data), size);
}

std::string ply_bytes(const Mesh& mesh) {
  std::string out = fmt::format(
      "ply\nformat binary_little_endian 1.0\ncomment shadelab bake: vertex colours are baked light, sRGB-encoded\n"
      "element vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\n"
      "property float ny\nproperty float nz\nproperty float red\nproperty float green\nproperty float blue\n"
      "element face {}\nproperty list uchar uint vertex_indices\nend_header\n",
      mesh.positions.size(), mesh.triangle_count());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3 c = mesh.colors[v];
    const float values[9] = {mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z,
                             mesh.normals[v].x,   mesh.normals[v].y,   mesh.normals[v].z,
                             linear_to_srgb(c.r), linear_to_srgb(c.g), linear_to_srgb(c.b)};
    append(out, values, sizeof values);
  }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const unsigned char three = 3;
    append(out, &three, 1);
    append(out, &mesh.indices[3 * t], 3 * sizeof(std::uint32_t));
  }
  return out;
}

std::string glb_bytes(const Mesh& mesh) {
  std::string bin;
  const auto view = [&](const void* data, std::size_t size) {
    const std::size_t offset = bin.size();
    append(bin, data, size);
    while (bin.size() % 4) bin.push_back('\0');
    return std::pair<std::size_t, std::size_t>{offset, size};
  };
  std::vector<Vec3> colours(mesh.colors.size());
  for (std::size_t v = 0; v < colours.size(); ++v) colours[v] = glm::clamp(mesh.colors[v], Vec3(0.0f), Vec3(1.0f));
  Bounds bounds;
  for (const Vec3& p : mesh.positions) bounds.extend(p);
  const std::size_t n = mesh.positions.size();
  const auto positions = view(mesh.positions.data(), n * sizeof(Vec3));
  const auto normals = view(mesh.normals.data(), n * sizeof(Vec3));
  const auto colour_view = view(colours.data(), n * sizeof(Vec3));
  const auto indices = view(mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
  using nlohmann::json;
  json views = json::array();
  for (const auto& [offset, size] : {positions, normals, colour_view})
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}, {"target", 34962}});
  views.push_back({{"buffer", 0}, {"byteOffset", indices.first}, {"byteLength", indices.second}, {"target", 34963}});
  const json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", "shadelab bake"}}},
      {"scene", 0},
      {"scenes", json::array({{{"nodes", json::array({0})}}})},
      {"nodes", json::array({{{"mesh", 0}}})},
      {"materials", json::array({{{"name", "baked"}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0}}}}})},
      {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"COLOR_0", 2}}},
                                                          {"indices", 3},
                                                          {"material", 0}}})}}})},
      {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"},
                                  {"min", {bounds.min.x, bounds.min.y, bounds.min.z}},
                                  {"max", {bounds.max.x, bounds.max.y, bounds.max.z}}},
                                 {{"bufferView", 1}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}},
                                 {{"bufferView", 2}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}},
                                 {{"bufferView", 3}, {"componentType", 5125}, {"count", mesh.indices.size()}, {"type", "SCALAR"}}})},
      {"bufferViews", views},
      {"buffers", json::array({{{"byteLength", bin.size()}}})}};
  std::string text = gltf.dump();
  while (text.size() % 4) text.push_back(' ');
  std::string out;
  const auto word = [&](std::uint32_t w) { append(out, &w, 4); };
  word(0x46546C67u);  // "glTF"
  word(2);
  word(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  word(static_cast<std::uint32_t>(text.size()));
  word(0x4E4F534Au);  // "JSON"
  out += text;
  word(static_cast<std::uint32_t>(bin.size()));
  word(0x004E4942u);  // "BIN\0"
  out += bin;
  return out;
}

}  // namespace

BakeResult bake_lighting(const Scene& scene, const RenderSettings& settings, const BakeOptions& options) {
  const WorldGeometry world = build_world_geometry(scene, settings.threads, settings.accelerator);
  Baker baker{scene, world, options, {}, prepare_lights(scene.lights), {}, 0, {}, {}, {}};
  baker.context = make_shading_context(scene, settings, baker.lights);
  // The input vertices first, lit once each (from any triangle that holds them: the normal is the vertex's).
  std::vector<std::pair<std::uint32_t, Vec3>> holder(world.positions.size(), {~0u, Vec3(0.0f)});
  for (std::size_t t = 0; t < world.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      Vec3 b(0.0f);
      b[k] = 1.0f;
      holder[world.vertex(t, k)] = {static_cast<std::uint32_t>(t), b};
    }
  baker.mesh.positions = world.positions;
  baker.mesh.normals = world.normals;
  baker.mesh.colors.assign(world.positions.size(), Vec3(0.0f));
  for (std::size_t v = 0; v < holder.size(); ++v) {
    if (holder[v].first != ~0u) baker.mesh.colors[v] = baker.light_at(holder[v].first, holder[v].second);
    baker.vertex_triangle.push_back(holder[v].first == ~0u ? 0u : holder[v].first);
    baker.vertex_barycentric.push_back(holder[v].second);
  }
  BakeResult result;
  result.input_triangles = world.triangle_count();
  for (std::size_t t = 0; t < world.triangle_count(); ++t) {
    const Piece root{{world.vertex(t, 0), world.vertex(t, 1), world.vertex(t, 2)},
                     {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)},
                     static_cast<std::uint32_t>(t),
                     0};
    baker.refine(root, result.triangles_cut);
  }
  baker.keep_used_vertices();
  // The indirect light last, at the final vertices: its Monte Carlo noise must not drive the cuts.
  if (options.indirect && world.triangle_count() > 0) {
    const std::vector<Vec3> indirect = indirect_irradiance_over_pi(scene, settings, world, baker.vertex_triangle,
                                                                   baker.vertex_barycentric, options.indirect_samples);
    for (std::size_t v = 0; v < indirect.size(); ++v) {
      const std::size_t t = baker.vertex_triangle[v];
      const Vec3 albedo = scene.materials[world.triangle_material[t]].front.diffuse * world.color_at(t, baker.vertex_barycentric[v]);
      baker.mesh.colors[v] += albedo * indirect[v];
    }
  }
  result.shadow_rays = baker.shadow_rays;
  result.mesh = std::move(baker.mesh);
  return result;
}

void write_baked_mesh(const std::string& path, const Mesh& mesh) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (extension == ".ply") return write_file_atomically(path, ply_bytes(mesh));
  if (extension == ".glb") return write_file_atomically(path, glb_bytes(mesh));
  throw InputError(path, "", "a baked mesh is written as .ply or .glb; got '" + extension + "'");
}

}  // namespace shadelab
