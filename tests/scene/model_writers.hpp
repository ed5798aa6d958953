// tests/scene/model_writers.hpp — tiny writers for the model formats, so tests can make the files they
// load (each a few lines, straight from the format's spec), and a comparison of meshes as triangle sets.
#pragma once

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "shadelab/scene/mesh.hpp"

namespace shadelab::test {

inline void write_file(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

template <class T>
void append(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

inline std::string to_obj(const Mesh& m) {
  std::string s = "# written by a shadelab test\no cube\n";
  for (Vec3 p : m.positions) s += fmt::format("v {:.9g} {:.9g} {:.9g}\n", p.x, p.y, p.z);
  for (Vec2 t : m.uvs) s += fmt::format("vt {:.9g} {:.9g}\n", t.x, t.y);
  for (Vec3 n : m.normals) s += fmt::format("vn {:.9g} {:.9g} {:.9g}\n", n.x, n.y, n.z);
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    s += "f";
    for (int k = 0; k < 3; ++k) s += fmt::format(" {0}/{0}/{0}", m.indices[i + static_cast<std::size_t>(k)] + 1);
    s += "\n";
  }
  return s;
}

inline std::string to_stl_ascii(const Mesh& m) {
  std::string s = "solid cube\n";
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3 n = face_normal(m, t);
    s += fmt::format("facet normal {:.9g} {:.9g} {:.9g}\n outer loop\n", n.x, n.y, n.z);
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = m.positions[m.indices[3 * t + static_cast<std::size_t>(k)]];
      s += fmt::format("  vertex {:.9g} {:.9g} {:.9g}\n", p.x, p.y, p.z);
    }
    s += " endloop\nendfacet\n";
  }
  return s + "endsolid cube\n";
}

inline std::string to_stl_binary(const Mesh& m) {
  std::string s(80, ' ');
  s.replace(0, 16, "binary from test");  // must not start with "solid"
  append<std::uint32_t>(s, static_cast<std::uint32_t>(m.triangle_count()));
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3 n = face_normal(m, t);
    for (int k = 0; k < 3; ++k) append<float>(s, n[k]);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) append<float>(s, m.positions[m.indices[3 * t + static_cast<std::size_t>(c)]][k]);
    append<std::uint16_t>(s, 0);
  }
  return s;
}

inline std::string ply_header(const Mesh& m, const char* format, const char* u = "s", const char* v = "t") {
  return fmt::format("ply\nformat {} 1.0\ncomment written by a shadelab test\nelement vertex {}\n"
                     "property float x\nproperty float y\nproperty float z\n"
                     "property float nx\nproperty float ny\nproperty float nz\n"
                     "property float {}\nproperty float {}\n"
                     "element face {}\nproperty list uchar uint vertex_indices\nend_header\n",
                     format, m.vertex_count(), u, v, m.triangle_count());
}

inline std::string to_ply_ascii(const Mesh& m, const char* u = "s", const char* v = "t") {
  std::string s = ply_header(m, "ascii", u, v);
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    const Vec3 p = m.positions[i], n = m.normals[i];
    const Vec2 t = m.uvs[i];
    s += fmt::format("{:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g}\n", p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y);
  }
  for (std::size_t i = 0; i < m.indices.size(); i += 3)
    s += fmt::format("3 {} {} {}\n", m.indices[i], m.indices[i + 1], m.indices[i + 2]);
  return s;
}

inline std::string to_ply_binary(const Mesh& m) {
  std::string s = ply_header(m, "binary_little_endian");
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    for (int k = 0; k < 3; ++k) append<float>(s, m.positions[i][k]);
    for (int k = 0; k < 3; ++k) append<float>(s, m.normals[i][k]);
    for (int k = 0; k < 2; ++k) append<float>(s, m.uvs[i][k]);
  }
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    append<std::uint8_t>(s, 3);
    for (int k = 0; k < 3; ++k) append<std::uint32_t>(s, m.indices[i + static_cast<std::size_t>(k)]);
  }
  return s;
}

// The buffer of a glTF with one indexed primitive: positions, normals, uvs (v flipped: glTF's v runs
// down the image), then uint32 indices; and the JSON that describes it (`buffer_uri` empty for .glb).
struct GltfParts {
  std::string json, bin;
};
inline GltfParts to_gltf(const Mesh& m, const std::string& buffer_uri) {
  GltfParts g;
  for (Vec3 p : m.positions) for (int k = 0; k < 3; ++k) append<float>(g.bin, p[k]);
  for (Vec3 n : m.normals) for (int k = 0; k < 3; ++k) append<float>(g.bin, n[k]);
  for (Vec2 t : m.uvs) {
    append<float>(g.bin, t.x);
    append<float>(g.bin, 1.0f - t.y);
  }
  for (std::uint32_t i : m.indices) append<std::uint32_t>(g.bin, i);
  Bounds b;
  for (Vec3 p : m.positions) b.extend(p);
  const std::size_t n = m.vertex_count(), v3 = 12 * n, v2 = 8 * n;
  g.json = fmt::format(
      R"({{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}], "nodes": [{{"mesh": 0}}],
"meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}}, "indices": 3}}]}}],
"buffers": [{{{}"byteLength": {}}}],
"bufferViews": [{{"buffer": 0, "byteOffset": 0, "byteLength": {}}}, {{"buffer": 0, "byteOffset": {}, "byteLength": {}}},
                {{"buffer": 0, "byteOffset": {}, "byteLength": {}}}, {{"buffer": 0, "byteOffset": {}, "byteLength": {}}}],
"accessors": [{{"bufferView": 0, "componentType": 5126, "count": {}, "type": "VEC3", "min": [{}, {}, {}], "max": [{}, {}, {}]}},
              {{"bufferView": 1, "componentType": 5126, "count": {}, "type": "VEC3"}},
              {{"bufferView": 2, "componentType": 5126, "count": {}, "type": "VEC2"}},
              {{"bufferView": 3, "componentType": 5125, "count": {}, "type": "SCALAR"}}]}})",
      buffer_uri.empty() ? std::string() : fmt::format(R"("uri": "{}", )", buffer_uri), g.bin.size(), v3, v3, v3, 2 * v3,
      v2, 2 * v3 + v2, 4 * m.indices.size(), n, b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z, n, n,
      m.indices.size());
  return g;
}

// A .glb: the 12-byte header, a JSON chunk and a BIN chunk, each padded to 4 bytes.
inline std::string to_glb(std::string json, std::string bin) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string s = "glTF";
  append<std::uint32_t>(s, 2);
  append<std::uint32_t>(s, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  append<std::uint32_t>(s, static_cast<std::uint32_t>(json.size()));
  s += "JSON" + json;
  append<std::uint32_t>(s, static_cast<std::uint32_t>(bin.size()));
  s += std::string("BIN\0", 4) + bin;
  return s;
}

// A triangle corner with what a round trip must keep.
struct Corner {
  Vec3 position, normal;
  Vec2 uv;
};
using Triangle = std::array<Corner, 3>;

inline bool corner_less(const Corner& a, const Corner& b) {
  auto key = [](const Corner& c) { return std::make_tuple(c.position.x, c.position.y, c.position.z); };
  return key(a) < key(b);
}

// Triangles as rotation-normalised corner triples (the smallest position first), sorted.
inline std::vector<Triangle> triangle_set(const Mesh& m) {
  std::vector<Triangle> out;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.indices[3 * t + static_cast<std::size_t>(k)];
      tri[static_cast<std::size_t>(k)] = {m.positions[v], m.normals.empty() ? Vec3(0.0f) : m.normals[v],
                                          m.uvs.empty() ? Vec2(0.0f) : m.uvs[v]};
    }
    const auto first = std::min_element(tri.begin(), tri.end(), corner_less);
    std::rotate(tri.begin(), first, tri.end());
    out.push_back(tri);
  }
  std::sort(out.begin(), out.end(), [](const Triangle& a, const Triangle& b) {
    for (int k = 0; k < 3; ++k) {
      if (corner_less(a[static_cast<std::size_t>(k)], b[static_cast<std::size_t>(k)])) return true;
      if (corner_less(b[static_cast<std::size_t>(k)], a[static_cast<std::size_t>(k)])) return false;
    }
    return false;
  });
  return out;
}

}  // namespace shadelab::test
