// src/scene/gltf_materials.cpp — glTF 2.0 materials as Phong materials, until full PBR lands.
//
// The metallic-roughness → Phong mapping (base colour b = baseColorFactor, linear; metallic m;
// roughness r; the textures' per-texel values are not folded in — textures are referenced, see below):
//   diffuse   ρd = b·(1 − m)          metals have no diffuse term
//   specular  ρs = mix(0.04, b, m)    F0: 4 % for dielectrics, the base colour for metals
//   shininess n  = 2/α² − 2, α = r²   the Blinn-Phong exponent whose lobe matches a Beckmann (≈ GGX)
//                                     distribution of roughness α (Walter et al. 2007), clamped to [1, 10000]
//   ambient   ρa = b                  the ambient term stands in for the environment a metal reflects;
//                                     without it a metal under point lights is black but for its highlight
//   emission  Le = emissiveFactor × KHR_materials_emissive_strength × the emissive texture's mean colour
//                                     (a Material has no emission map, so the mean keeps its brightness right)
// KHR_materials_pbrSpecularGlossiness maps the same way: ρd = diffuseFactor·(1 − max(specularFactor)),
// ρs = specularFactor, r = 1 − glossiness. Alpha, occlusion and metallicRoughnessTexture are ignored.
//
// Textures: baseColorTexture → diffuse_map and normalTexture → normal_map. An external image is a file
// path (resolved against the .gltf); an image inside the file (.glb buffer view or data: URI) is decoded
// into ModelData::embedded_textures and named "embedded:N". doubleSided → ModelData::two_sided.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "scene/gltf_accessors.hpp"
#include "shadelab/image/encode.hpp"

namespace shadelab::detail {
namespace {

Vec3 vec3_of(const std::vector<double>& v, Vec3 fallback) {
  if (v.size() < 3) return fallback;
  const Vec3 r(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  return is_finite(r) ? glm::max(r, Vec3(0.0f)) : fallback;
}

Vec3 vec3_of(const tinygltf::Value& v, Vec3 fallback) {
  if (!v.IsArray() || v.ArrayLen() < 3) return fallback;
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = static_cast<float>(v.Get(i).GetNumberAsDouble());
  return is_finite(r) ? glm::max(r, Vec3(0.0f)) : fallback;
}

float number_of(const tinygltf::Value& object, const char* key, float fallback) {
  if (!object.IsObject() || !object.Has(key) || !object.Get(key).IsNumber()) return fallback;
  const auto v = static_cast<float>(object.Get(key).GetNumberAsDouble());
  return std::isfinite(v) ? v : fallback;
}

int texture_index_of(const tinygltf::Value& object, const char* key) {
  if (!object.IsObject() || !object.Has(key)) return -1;
  const tinygltf::Value& info = object.Get(key);
  return info.IsObject() && info.Has("index") && info.Get("index").IsNumber() ? info.Get("index").GetNumberAsInt() : -1;
}

// "%20" and friends, as URIs in .gltf files are percent-encoded.
std::string percent_decode(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

bool decoded(const tinygltf::Image& image) {
  const std::size_t bytes = image.bits == 16 ? 2 : 1;
  return image.width > 0 && image.height > 0 && image.component > 0 && (image.bits == 8 || image.bits == 16) &&
         image.image.size() >= static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                                    static_cast<std::size_t>(image.component) * bytes;
}

// Channel k of pixel i as stored, in [0,1].
float channel(const tinygltf::Image& image, std::size_t i, int k) {
  const std::size_t at = i * static_cast<std::size_t>(image.component) + static_cast<std::size_t>(std::min(k, image.component - 1));
  if (image.bits == 16) return static_cast<float>(image.image[2 * at] | (image.image[2 * at + 1] << 8)) / 65535.0f;
  return static_cast<float>(image.image[at]) / 255.0f;
}

Image to_image(const tinygltf::Image& source) {
  Image image(source.width, source.height);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = Vec3(channel(source, i, 0), channel(source, i, 1), channel(source, i, 2));
  return image;
}

// The mean linear colour of an sRGB-encoded image (glTF colour textures are sRGB).
std::optional<Vec3> mean_color(const tinygltf::Image& image) {
  if (!decoded(image)) return std::nullopt;
  DVec3 sum(0.0);
  const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) sum[k] += srgb_to_linear(channel(image, i, k));
  return Vec3(sum / static_cast<double>(n));
}

struct TextureTable {
  const GltfContext& c;
  ModelData& model;
  std::map<int, std::string> by_image;

  const tinygltf::Image* image_of(int texture) const {
    const tinygltf::Model& m = c.model;
    if (texture < 0 || static_cast<std::size_t>(texture) >= m.textures.size()) return nullptr;
    const int source = m.textures[static_cast<std::size_t>(texture)].source;
    if (source < 0 || static_cast<std::size_t>(source) >= m.images.size()) return nullptr;
    return &m.images[static_cast<std::size_t>(source)];
  }

  // A file path or "embedded:N"; empty (with a warning) where the texture cannot be had.
  std::string reference(int texture, const std::string& what) {
    if (texture < 0) return {};
    const tinygltf::Image* image = image_of(texture);
    if (!image) {
      model.warnings.push_back(fmt::format("{}: {}: texture {} does not exist; ignored", c.path, what, texture));
      return {};
    }
    const int source = c.model.textures[static_cast<std::size_t>(texture)].source;
    if (auto it = by_image.find(source); it != by_image.end()) return it->second;
    std::string ref;
    if (!image->uri.empty() && image->uri.rfind("data:", 0) != 0) {
      const std::filesystem::path p = std::filesystem::path(c.path).parent_path() / percent_decode(image->uri);
      ref = p.lexically_normal().string();
    } else if (decoded(*image)) {
      ref = fmt::format("embedded:{}", model.embedded_textures.size());
      model.embedded_textures.push_back(to_image(*image));
    } else {
      model.warnings.push_back(fmt::format("{}: {}: image {} could not be decoded; ignored", c.path, what, source));
    }
    by_image.emplace(source, ref);
    if (!ref.empty()) model.textures.push_back(ref);
    return ref;
  }
};

float shininess_from_roughness(float roughness) {
  const float alpha = std::clamp(roughness, 0.0f, 1.0f) * std::clamp(roughness, 0.0f, 1.0f);
  if (alpha < 1e-3f) return 10000.0f;
  return std::clamp(2.0f / (alpha * alpha) - 2.0f, 1.0f, 10000.0f);
}

}  // namespace

void convert_gltf_materials(const GltfContext& c, ModelData& model) {
  TextureTable textures{c, model, {}};
  for (std::size_t i = 0; i < c.model.materials.size(); ++i) {
    const tinygltf::Material& g = c.model.materials[i];
    const std::string what = fmt::format("materials[{}]", i);
    Material material;
    material.name = g.name.empty() ? what : g.name;
    SurfaceMaterial& s = material.front;

    const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
    Vec3 base = vec3_of(pbr.baseColorFactor, Vec3(1.0f));
    float metallic = std::clamp(static_cast<float>(pbr.metallicFactor), 0.0f, 1.0f);
    float roughness = std::clamp(static_cast<float>(pbr.roughnessFactor), 0.0f, 1.0f);
    if (!std::isfinite(metallic)) metallic = 1.0f;
    if (!std::isfinite(roughness)) roughness = 1.0f;
    int base_texture = pbr.baseColorTexture.index;
    Vec3 specular = glm::mix(Vec3(0.04f), base, metallic);
    Vec3 diffuse = base * (1.0f - metallic);

    if (auto it = g.extensions.find("KHR_materials_pbrSpecularGlossiness"); it != g.extensions.end()) {
      const tinygltf::Value& sg = it->second;
      if (sg.IsObject() && sg.Has("diffuseFactor")) base = vec3_of(sg.Get("diffuseFactor"), Vec3(1.0f));
      specular = sg.IsObject() && sg.Has("specularFactor") ? vec3_of(sg.Get("specularFactor"), Vec3(1.0f)) : Vec3(1.0f);
      roughness = 1.0f - std::clamp(number_of(sg, "glossinessFactor", 1.0f), 0.0f, 1.0f);
      diffuse = base * (1.0f - std::min(max_component(specular), 1.0f));
      if (int t = texture_index_of(sg, "diffuseTexture"); t >= 0) base_texture = t;
    }
    s.diffuse = diffuse;
    s.ambient = base;
    s.specular = specular;
    s.shininess = shininess_from_roughness(roughness);

    s.emission = vec3_of(g.emissiveFactor, Vec3(0.0f));
    if (auto it = g.extensions.find("KHR_materials_emissive_strength"); it != g.extensions.end())
      s.emission *= std::max(number_of(it->second, "emissiveStrength", 1.0f), 0.0f);
    if (g.emissiveTexture.index >= 0 && s.emission != Vec3(0.0f)) {
      const tinygltf::Image* image = textures.image_of(g.emissiveTexture.index);
      const std::optional<Vec3> mean = image ? mean_color(*image) : std::nullopt;
      s.emission *= mean.value_or(Vec3(0.0f));
      textures.reference(g.emissiveTexture.index, what + ".emissiveTexture");
    }
    if (g.extensions.count("KHR_materials_unlit")) {  // unlit: the base colour as it is, whatever the light
      s.emission = base;
      s.diffuse = s.specular = s.ambient = Vec3(0.0f);
    }

    s.diffuse_map = textures.reference(base_texture, what + ".baseColorTexture");
    s.normal_map = textures.reference(g.normalTexture.index, what + ".normalTexture");
    material.back = material.front;
    model.two_sided = model.two_sided || g.doubleSided;
    model.materials.push_back(std::move(material));
  }
}

}  // namespace shadelab::detail
