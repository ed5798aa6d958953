// shadelab/shading/texture.hpp — textures: linear float texels, a full mip chain, wrap modes, filtering.
//
// Owns: Texture (decoded once, sampled by every renderer), the texture-coordinate conventions, the
// level-of-detail rule, and TextureSet — the textures of a scene's materials, loaded once per render.
// Must not touch: lighting (surface.hpp applies textures to a material side, lighting.hpp lights it).
//
// Conventions (OpenGL's):
//   * uv (0,0) is the lower-left corner of the picture, (1,1) the upper right: a texel row y counted
//     from the top of the image file holds v ∈ [(H−1−y)/H, (H−y)/H]. Texel (i, j) of a level has its
//     centre at uv ((i + ½)/W, (j + ½)/H), j counted from the bottom.
//   * colour textures (diffuse_map) are sRGB-decoded to linear before the mip chain is filtered; data
//     textures (bump_map, normal_map) keep their stored values (8-bit: v/255). Float files (.pfm, .exr)
//     are linear already and are never decoded.
//   * level k is max(1, ⌊W/2^k⌋) × max(1, ⌊H/2^k⌋), down to 1×1, each texel the area-weighted box
//     average of the texels of level k−1 it covers (a plain 2×2 mean for even sizes).
//   * wrap: repeat, clamp (GL_CLAMP_TO_EDGE), mirror (GL_MIRRORED_REPEAT), OpenGL 4.6 §8.14.2.
//   * filtering: nearest (GL_NEAREST, level 0), bilinear (GL_LINEAR, level 0), trilinear
//     (GL_LINEAR_MIPMAP_LINEAR: bilinear in the two levels around λ, blended by its fraction; GL_LINEAR
//     on level 0 when magnified, λ ≤ 0).
#pragma once

#include <deque>
#include <span>
#include <string>
#include <vector>

#include "shadelab/core/math.hpp"
#include "shadelab/image/image.hpp"
#include "shadelab/scene/material.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

enum class TextureEncoding { srgb, linear };
enum class TextureFilter { nearest, bilinear, trilinear };

// How far the texture coordinates move per pixel: ∂(u,v)/∂x and ∂(u,v)/∂y, in uv units per pixel. Zero
// (the default) is "no footprint": level 0. Both back ends compute it exactly at the pixel centre (the
// rasterizer from the triangle's projective plane, the ray caster from ray differentials).
struct TextureFootprint {
  Vec2 duv_dx{0.0f};
  Vec2 duv_dy{0.0f};
};

// One level of a mip chain; texel (i, j) at texels[j·width + i], row j = 0 at the bottom (v = 0).
struct MipLevel {
  int width = 0;
  int height = 0;
  std::vector<Vec3> texels;
};

// Texel index i of a level `size` texels wide, wrapped (OpenGL 4.6 §8.14.2, Table 8.20).
inline int wrap_texel(int i, int size, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::clamp: return i < 0 ? 0 : (i >= size ? size - 1 : i);
    case TextureWrap::mirror: {
      const int period = 2 * size;
      int m = i % period;
      if (m < 0) m += period;
      return m < size ? m : period - 1 - m;
    }
    case TextureWrap::repeat: break;
  }
  const int m = i % size;
  return m < 0 ? m + size : m;
}

class Texture {
 public:
  Texture() = default;
  // The texture of `image` (row 0 at the top, as every Image), decoded as `encoding` says, with its mips.
  static Texture from_image(const Image& image, TextureEncoding encoding);

  bool empty() const { return levels_.empty(); }
  int width() const { return levels_.empty() ? 0 : levels_[0].width; }
  int height() const { return levels_.empty() ? 0 : levels_[0].height; }
  int level_count() const { return static_cast<int>(levels_.size()); }
  const MipLevel& level(int k) const { return levels_[static_cast<std::size_t>(k)]; }

  // Texel (i, j) of `level` (j from the bottom), the indices wrapped.
  Vec3 texel(int level, int i, int j, TextureWrap wrap) const {
    const MipLevel& l = levels_[static_cast<std::size_t>(level)];
    return l.texels[static_cast<std::size_t>(wrap_texel(j, l.height, wrap)) * static_cast<std::size_t>(l.width) +
                    static_cast<std::size_t>(wrap_texel(i, l.width, wrap))];
  }

  // GL_NEAREST: the texel (⌊u·W⌋, ⌊v·H⌋) of `level`.
  Vec3 sample_nearest(Vec2 uv, int level, TextureWrap wrap = TextureWrap::repeat) const;
  // GL_LINEAR: with s = u·W − ½, t = v·H − ½, i = ⌊s⌋, α = s − i (and j, β likewise):
  //   (1−α)(1−β)·T[i,j] + α(1−β)·T[i+1,j] + (1−α)β·T[i,j+1] + αβ·T[i+1,j+1].
  Vec3 sample_bilinear(Vec2 uv, int level, TextureWrap wrap = TextureWrap::repeat) const;
  // OpenGL 4.6 §8.14.1: ρ = max(|(∂u/∂x·W, ∂v/∂x·H)|, |(∂u/∂y·W, ∂v/∂y·H)|), λ = log2 ρ (−∞ for ρ = 0).
  float lod(const TextureFootprint& footprint) const;
  // GL_LINEAR_MIPMAP_LINEAR (§8.14.3): λ ≤ 0 → bilinear on level 0; else d = min(⌊λ⌋, q) with q the last
  // level, bilinear on d and min(d+1, q) blended by λ − ⌊λ⌋ (levels past q: q alone).
  Vec3 sample_trilinear(Vec2 uv, const TextureFootprint& footprint, TextureWrap wrap = TextureWrap::repeat) const;
  // One of the three filters; nearest and bilinear ignore the footprint (level 0).
  Vec3 sample(Vec2 uv, const TextureFootprint& footprint, TextureWrap wrap, TextureFilter filter) const;

  // The gradient (∂h/∂u, ∂h/∂v) of the height h = mean of the channels, by central differences one texel
  // apart at the level(s) the filter samples: ∂h/∂u ≈ (h(u + 1/W_k, v) − h(u − 1/W_k, v))·W_k/2 with h
  // sampled bilinearly on level k (W_k its width), blended across levels as sample_trilinear blends.
  Vec2 height_gradient(Vec2 uv, const TextureFootprint& footprint, TextureWrap wrap, TextureFilter filter) const;

 private:
  Vec2 height_gradient_at(Vec2 uv, int level, TextureWrap wrap) const;
  std::vector<MipLevel> levels_;
};

// The maps of one material side, resolved to textures (null = none), with how to sample them.
struct SurfaceTextures {
  const Texture* diffuse = nullptr;  // sRGB-decoded colour, multiplies ρd and ρa
  const Texture* bump = nullptr;     // height (linear), perturbs the normal (surface.hpp)
  const Texture* normal = nullptr;   // tangent-space normal (linear), replaces the normal (surface.hpp)
  float bump_scale = 1.0f;
  TextureWrap wrap = TextureWrap::repeat;
  TextureFilter filter = TextureFilter::trilinear;

  bool any() const { return diffuse || bump || normal; }
  bool perturbs_normal() const { return bump || normal; }
};

struct MaterialTextures {
  SurfaceTextures front, back;
  bool any() const { return front.any() || back.any(); }
  bool perturbs_normal() const { return front.perturbs_normal() || back.perturbs_normal(); }
  bool needs_tangents() const { return front.normal || back.normal; }
};

struct TextureOptions {
  TextureFilter filter = TextureFilter::trilinear;
  // Images for the references "embedded:N" (a glTF file's own images, ModelData::embedded_textures),
  // as stored: 8-bit values / 255. A reference to an image not given here is dropped with a warning.
  std::span<const Image> embedded;
};

// Every texture a scene's materials refer to, each distinct (file, encoding) decoded once.
struct TextureSet {
  std::deque<Texture> textures;  // a deque: the materials point into it
  std::vector<MaterialTextures> materials;  // one per Scene::materials entry
  std::vector<std::string> warnings;  // maps that were dropped (an embedded image not available)

  // The textures of material `index` (none where the scene has no such material).
  const MaterialTextures& of(std::size_t index) const {
    static const MaterialTextures none;
    return index < materials.size() ? materials[index] : none;
  }
  bool empty() const {
    for (const MaterialTextures& m : materials)
      if (m.any()) return false;
    return true;
  }
};

// Loads the textures of every material of `scene`. A missing or undecodable file throws InputError
// naming the file and the material — before any pixel is drawn.
TextureSet load_textures(const Scene& scene, const TextureOptions& options = {});

}  // namespace shadelab
