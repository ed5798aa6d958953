// src/shading/texture_set.cpp — loading the textures of a scene's materials, once per render.
//
// Owns: which files are read, how (colour or data), and the errors a user sees for a bad texture.
// Must not touch: sampling (texture.cpp), file formats (the image module's read_image).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <utility>

#include "shadelab/core/error.hpp"
#include "shadelab/core/input.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/shading/texture.hpp"

namespace shadelab {
namespace {

constexpr std::string_view kEmbeddedPrefix = "embedded:";

// Float formats hold linear values already: an sRGB curve on them would be applied twice.
bool is_float_file(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == "pfm" || ext == "exr" || ext == "hdr";
}

struct Loader {
  const Scene& scene;
  const TextureOptions& options;
  TextureSet& set;
  std::map<std::pair<std::string, TextureEncoding>, const Texture*> loaded;
  std::uint64_t decoded_bytes = 0;  // of every texture so far, as stored (12 bytes a pixel)

  // One file under many names (links, "./a.png" and "a.png") is decoded once: its key is the path with
  // links resolved.
  static std::string file_key(const std::string& path) {
    if (path.starts_with(kEmbeddedPrefix)) return path;
    std::error_code ec;
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(path, ec);
    return ec ? path : resolved.string();
  }

  void count(const std::string& path, const Image& image) {
    decoded_bytes += image.pixels.size() * sizeof(Vec3);
    check_budget(path, "the scene's textures (decoded, in bytes)", decoded_bytes, input_limits().texture_bytes,
                 "--max-texture-bytes");
  }

  // The texture for one map of material `m` (`key` names the map in messages); null when it is dropped.
  const Texture* get(const std::string& path, TextureEncoding encoding, const Material& m, const char* key) {
    if (path.empty()) return nullptr;
    const std::string file = file_key(path);
    const auto found = loaded.find({file, encoding});
    if (found != loaded.end()) return found->second;
    const Texture* texture = nullptr;
    if (path.starts_with(kEmbeddedPrefix)) {
      std::size_t index = 0;
      const std::string_view number = std::string_view(path).substr(kEmbeddedPrefix.size());
      const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), index);
      // The scene's own images (from its model files) unless the caller gives others.
      const std::span<const Image> images = options.embedded.empty() ? std::span<const Image>(scene.images)
                                                                      : options.embedded;
      if (error == std::errc() && end == number.data() + number.size() && index < images.size()) {
        count(path, images[index]);
        set.textures.push_back(Texture::from_image(images[index], encoding));
        texture = &set.textures.back();
      } else {
        // The hook for a model's own images: until the scene carries them, the map is left out.
        set.warnings.push_back("material \"" + m.name + "\": " + key + " " + path +
                               " is an embedded image this render was not given; the map is ignored");
      }
    } else {
      Image image;
      try {
        image = read_image(path);
      } catch (const InputError& e) {
        // One line: the file, then which material wants it, then why it failed.
        throw InputError(path, "material \"" + m.name + "\" " + key,
                         "cannot read the texture: " + (e.message().empty() ? std::string(e.what()) : e.message()));
      }
      count(path, image);
      // A float file may hold NaN or infinite texels: they would spread through every filter tap and into
      // the picture. Read as 0, with a warning.
      std::size_t not_finite = 0;
      for (Vec3& texel : image.pixels)
        for (int c = 0; c < 3; ++c)
          if (!std::isfinite(texel[c])) texel[c] = 0.0f, ++not_finite;
      if (not_finite > 0)
        set.warnings.push_back(path + ": " + std::to_string(not_finite) +
                               " texel values are not finite (NaN or infinity); read as 0");
      const TextureEncoding stored = is_float_file(path) ? TextureEncoding::linear : encoding;
      set.textures.push_back(Texture::from_image(image, stored));
      texture = &set.textures.back();
    }
    loaded[{file, encoding}] = texture;
    return texture;
  }

  SurfaceTextures side(const SurfaceMaterial& s, const Material& m) {
    SurfaceTextures t;
    t.diffuse = get(s.diffuse_map, TextureEncoding::srgb, m, "diffuse_map");
    t.bump = get(s.bump_map, TextureEncoding::linear, m, "bump_map");
    t.normal = get(s.normal_map, TextureEncoding::linear, m, "normal_map");
    t.bump_scale = s.bump_scale;
    t.wrap = s.wrap;
    t.filter = options.filter;
    return t;
  }
};

}  // namespace

TextureSet load_textures(const Scene& scene, const TextureOptions& options) {
  TextureSet set;
  Loader loader{scene, options, set, {}};
  set.materials.reserve(scene.materials.size());
  for (const Material& m : scene.materials) {
    MaterialTextures textures;
    textures.front = loader.side(m.front, m);
    textures.back = loader.side(m.back, m);
    set.materials.push_back(textures);
  }
  return set;
}

}  // namespace shadelab
