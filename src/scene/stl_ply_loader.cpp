// src/scene/stl_ply_loader.cpp — STL (ASCII and binary) and PLY (ASCII and binary) via assimp, and
// the glTF files tinygltf cannot read (glTF 1.0, Draco).
//
// Before assimp sees a file we check that the element counts its header declares fit in the file
// (a binary STL holds 84 + 50·n bytes; a PLY's elements need at least so many bytes each): assimp
// trusts those counts and a forged one makes it allocate without bound. STL facet normals are
// dropped and the vertices welded, so finish_model can give the mesh crease-angle smooth normals
// (STL has no vertex normals; its facet normals are often zero or wrong anyway).
//
// Colours: PLY colours (uchar red/green/blue, or float) are display values: decoded from sRGB to
// linear (uchar / 255 first, which assimp does). PLY texture coordinates come under any of the usual
// names (s/t, u/v, texture_u/texture_v, texture_s/texture_t): assimp's PLY reader knows them all.
#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include "scene/model_loaders.hpp"
#include "shadelab/core/error.hpp"
#include "shadelab/core/input.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/image/encode.hpp"

namespace shadelab::detail {
namespace {

namespace fs = std::filesystem;

std::uintmax_t file_size(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  return ec ? 0 : size;
}

void check_stl(const std::string& path, ModelData& out) {
  const std::uintmax_t size = file_size(path);
  if (size == 0) throw InputError(path, "", "the file is empty");
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 84> head{};
  in.read(reinterpret_cast<char*>(head.data()), 84);
  const bool solid = std::string(head.begin(), head.begin() + 5) == "solid";
  const std::uint64_t count = head[80] | (head[81] << 8) | (head[82] << 16) | (std::uint64_t{head[83]} << 24);
  const std::uint64_t needed = 84 + 50 * count;
  // Some binary files start with "solid" too; then only an exact size says binary (as in assimp).
  if (solid && (size < 84 || needed != size)) return;  // ASCII: assimp reads it line by line
  if (size < 84) throw InputError(path, "", fmt::format("{} bytes is too short for a binary STL (expected at least 84)", size));
  if (needed > size)
    throw InputError(path, "", fmt::format("binary STL declares {} triangles, which need {} bytes, but the file has {}", count,
                                           needed, size));
  if (needed < size)
    out.warnings.push_back(fmt::format("{}: {} bytes after the {} declared triangles were ignored", path, size - needed, count));
}

std::size_t ply_type_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

void check_ply(const std::string& path) {
  const std::uintmax_t size = file_size(path);
  if (size == 0) throw InputError(path, "", "the file is empty");
  std::ifstream in(path, std::ios::binary);
  std::string line, format;
  std::uintmax_t header_bytes = 0, minimum = 0;
  std::uint64_t element_count = 0;
  std::string element;
  bool ended = false;
  auto close_element = [&](std::uint64_t bytes_each) { minimum += element_count * bytes_each; };
  std::uint64_t bytes_each = 0;
  // Any number of header lines (comments included) up to the file's own size, which bounds the loop.
  for (int n = 0; header_bytes <= size && std::getline(in, line); ++n) {
    header_bytes += line.size() + 1;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (n == 0 && keyword != "ply") throw InputError(path, "line 1", "expected the PLY magic word \"ply\"");
    if (keyword == "format") words >> format;
    if (keyword == "element") {
      close_element(bytes_each);
      bytes_each = 0;
      if (!(words >> element >> element_count))
        throw InputError(path, fmt::format("line {}", n + 1), "expected \"element NAME COUNT\"");
    }
    if (keyword == "property") {
      std::string type;
      words >> type;
      const bool binary = format != "ascii";
      if (type == "list") {  // a list is at least its count
        std::string count_type;
        words >> count_type;
        bytes_each += binary ? std::max<std::size_t>(ply_type_size(count_type), 1) : 2;
      } else {
        bytes_each += binary ? std::max<std::size_t>(ply_type_size(type), 1) : 2;  // ASCII: a digit and a space
      }
    }
    if (keyword == "end_header") {
      ended = true;
      break;
    }
  }
  if (!ended) throw InputError(path, "", "no end_header in the PLY header");
  close_element(bytes_each);
  if (header_bytes > size || minimum > size - header_bytes)
    throw InputError(path, "", fmt::format("truncated: the header declares elements that need at least {} bytes, but {} follow it",
                                           minimum, size - std::min(size, header_bytes)));
}

Mat4 to_mat4(const aiMatrix4x4& a) {
  Mat4 m;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[col][row] = a[static_cast<unsigned>(row)][static_cast<unsigned>(col)];
  return m;
}

Vec3 material_color(const aiMaterial& m, const char* key, unsigned type, unsigned index, Vec3 fallback) {
  aiColor3D c;
  if (m.Get(key, type, index, c) != AI_SUCCESS) return fallback;
  const Vec3 v(c.r, c.g, c.b);
  return is_finite(v) ? glm::max(v, Vec3(0.0f)) : fallback;
}

Material convert_material(const aiMaterial& m, const fs::path& folder, ModelData& out) {
  Material material;
  aiString name;
  if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) material.name = name.C_Str();
  SurfaceMaterial& s = material.front;
  s.diffuse = material_color(m, AI_MATKEY_COLOR_DIFFUSE, s.diffuse);
  s.ambient = material_color(m, AI_MATKEY_COLOR_AMBIENT, s.ambient);
  s.specular = material_color(m, AI_MATKEY_COLOR_SPECULAR, s.specular);
  s.emission = material_color(m, AI_MATKEY_COLOR_EMISSIVE, s.emission);
  float shininess = 0.0f;
  if (m.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS && std::isfinite(shininess))
    s.shininess = std::clamp(shininess, 0.0f, 10000.0f);
  aiString texture;
  if (m.GetTexture(aiTextureType_DIFFUSE, 0, &texture) == AI_SUCCESS && texture.length > 0) {
    if (texture.C_Str()[0] == '*') {
      out.warnings.push_back(fmt::format("material \"{}\": embedded texture {} is not kept", material.name, texture.C_Str()));
    } else {
      s.diffuse_map = (folder / texture.C_Str()).lexically_normal().string();
      if (std::find(out.textures.begin(), out.textures.end(), s.diffuse_map) == out.textures.end())
        out.textures.push_back(s.diffuse_map);
    }
  }
  material.back = material.front;
  return material;
}

struct Context {
  const aiScene& scene;
  ModelData& out;
  bool decode_srgb_colors;
  bool own_materials;
};

Mesh convert_mesh(const aiMesh& a, bool decode_srgb) {
  Mesh mesh;
  mesh.positions.resize(a.mNumVertices);
  for (unsigned v = 0; v < a.mNumVertices; ++v) mesh.positions[v] = Vec3(a.mVertices[v].x, a.mVertices[v].y, a.mVertices[v].z);
  if (a.mNormals) {
    mesh.normals.resize(a.mNumVertices);
    for (unsigned v = 0; v < a.mNumVertices; ++v) mesh.normals[v] = Vec3(a.mNormals[v].x, a.mNormals[v].y, a.mNormals[v].z);
  }
  if (a.mTextureCoords[0]) {
    mesh.uvs.resize(a.mNumVertices);
    for (unsigned v = 0; v < a.mNumVertices; ++v) mesh.uvs[v] = Vec2(a.mTextureCoords[0][v].x, a.mTextureCoords[0][v].y);
  }
  if (a.mColors[0]) {
    mesh.colors.resize(a.mNumVertices);
    for (unsigned v = 0; v < a.mNumVertices; ++v) {
      const aiColor4D& c = a.mColors[0][v];
      mesh.colors[v] = decode_srgb ? Vec3(srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)) : Vec3(c.r, c.g, c.b);
    }
  }
  for (unsigned f = 0; f < a.mNumFaces; ++f) {
    const aiFace& face = a.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines: not drawn
    for (unsigned k = 0; k < 3; ++k) {
      if (face.mIndices[k] >= a.mNumVertices) throw InputError("a face refers to a vertex that does not exist");
      mesh.indices.push_back(face.mIndices[k]);
    }
  }
  return mesh;
}

void walk(const Context& c, const aiNode& node, const Mat4& parent, int depth) {
  if (depth > 256) throw InputError("the node hierarchy is more than 256 levels deep");
  const Mat4 world = parent * to_mat4(node.mTransformation);
  const Mat3 normal = normal_matrix(world);
  const bool mirrored = glm::determinant(Mat3(world)) < 0.0f;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    if (node.mMeshes[i] >= c.scene.mNumMeshes) continue;
    const aiMesh& a = *c.scene.mMeshes[node.mMeshes[i]];
    Mesh mesh = convert_mesh(a, c.decode_srgb_colors);
    if (mesh.indices.empty()) continue;
    for (Vec3& p : mesh.positions) p = transform_point(world, p);
    for (Vec3& n : mesh.normals) n = normal * n;
    if (mirrored)
      for (std::size_t t = 0; t < mesh.indices.size(); t += 3) std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
    c.out.meshes.push_back(std::move(mesh));
    c.out.mesh_materials.push_back(c.own_materials ? a.mMaterialIndex : ~0u);
    c.out.mesh_names.push_back(a.mName.length ? a.mName.C_Str() : node.mName.C_Str());
  }
  for (unsigned i = 0; i < node.mNumChildren; ++i) walk(c, *node.mChildren[i], world, depth + 1);
}

void check_faces(const aiScene& scene, const std::string& path) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (!mesh || (mesh->mNumVertices > 0 && !mesh->mVertices) || (mesh->mNumFaces > 0 && !mesh->mFaces))
      throw InputError(path, "", fmt::format("mesh {} is incomplete", m));
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices > 0 && !face.mIndices) throw InputError(path, "", fmt::format("mesh {} face {} is incomplete", m, f));
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw InputError(path, "", fmt::format("face {} refers to vertex {}, but the mesh has {} (expected valid indices)", f,
                                                 face.mIndices[k], mesh->mNumVertices));
    }
  }
}

std::string first_line(std::string s) {
  s = s.substr(0, s.find('\n'));
  return s.empty() ? "cannot read the file" : s;
}

}  // namespace

ModelData load_with_assimp(const std::string& path, const std::string& why) {
  ModelData out;
  const std::string ext = lower_extension(path);
  const bool stl = ext == ".stl", ply = ext == ".ply";
  out.z_up = stl;
  check_input_file(path);  // assimp opens the file itself: a FIFO or a device would block or never end
  if (stl) check_stl(path, out);
  if (ply) check_ply(path);
  if (!why.empty()) out.warnings.push_back(fmt::format("{}: {}", path, why));

  Assimp::Importer importer;
  // No aiProcess_SortByPType: it fails on an empty mesh (an STL's empty "solid"); convert_mesh skips
  // point and line faces itself.
  unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices;
  if (stl) {
    importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
    flags |= aiProcess_RemoveComponent;
  }
  // Read first, check the indices, then post-process: assimp's steps trust the indices, and its own
  // validation step refuses whole files for one empty part (an STL's empty "solid").
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene) throw InputError(path, "", "cannot read the file: " + first_line(importer.GetErrorString()));
  check_faces(*scene, path);
  scene = importer.ApplyPostProcessing(flags);
  if (!scene) {
    const std::string error = first_line(importer.GetErrorString());
    if (error.find("No meshes remaining") != std::string::npos)
      throw InputError(path, "", "the model has no triangles (points and lines are not drawn)");
    throw InputError(path, "", "cannot read the file: " + error);
  }
  if (!scene->mRootNode || scene->mNumMeshes == 0)
    throw InputError(path, "", "the model has no triangles (points and lines are not drawn)");

  // STL and PLY carry no materials (assimp invents a grey one): they get our default.
  const bool own_materials = !stl && !ply;
  if (own_materials)
    for (unsigned i = 0; i < scene->mNumMaterials; ++i)
      out.materials.push_back(convert_material(*scene->mMaterials[i], fs::path(path).parent_path(), out));
  try {
    walk(Context{*scene, out, ply, own_materials}, *scene->mRootNode, Mat4(1.0f), 0);
  } catch (const InputError& e) {
    throw InputError(path, "", e.message());
  }
  return out;
}

}  // namespace shadelab::detail
