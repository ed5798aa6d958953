// src/shading/texture.cpp — decoding, the mip chain, and the three filters (texture.hpp).
//
// Owns: Texture's construction and sampling. Must not touch: lighting, file formats (the image module
// reads the files; texture_set.cpp decides which files to read).
#include "shadelab/shading/texture.hpp"

#include <algorithm>
#include <cmath>

#include "shadelab/image/encode.hpp"

namespace shadelab {
namespace {

// One axis of a box filter from `from` texels down to `to`: destination texel d covers the source
// interval [d·r, (d+1)·r), r = from/to, and takes each source texel with the length it overlaps, / r.
struct BoxTap {
  int source;
  float weight;
};
std::vector<std::vector<BoxTap>> box_taps(int from, int to) {
  std::vector<std::vector<BoxTap>> taps(static_cast<std::size_t>(to));
  const double ratio = static_cast<double>(from) / to;
  for (int d = 0; d < to; ++d) {
    const double begin = d * ratio, end = (d + 1) * ratio;
    for (int s = static_cast<int>(std::floor(begin)); s < std::min(from, static_cast<int>(std::ceil(end))); ++s) {
      const double overlap = std::min(end, s + 1.0) - std::max(begin, static_cast<double>(s));
      if (overlap > 1e-12) taps[static_cast<std::size_t>(d)].push_back({s, static_cast<float>(overlap / ratio)});
    }
  }
  return taps;
}

// The next level: max(1, ⌊W/2⌋) × max(1, ⌊H/2⌋), box-filtered (separably, x then y).
MipLevel downsample(const MipLevel& src) {
  MipLevel dst;
  dst.width = std::max(1, src.width / 2);
  dst.height = std::max(1, src.height / 2);
  const auto taps_x = box_taps(src.width, dst.width), taps_y = box_taps(src.height, dst.height);
  std::vector<Vec3> rows(static_cast<std::size_t>(dst.width) * static_cast<std::size_t>(src.height), Vec3(0.0f));
  for (int j = 0; j < src.height; ++j)
    for (int i = 0; i < dst.width; ++i) {
      Vec3 sum(0.0f);
      for (const BoxTap& t : taps_x[static_cast<std::size_t>(i)])
        sum += t.weight * src.texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(src.width) +
                                     static_cast<std::size_t>(t.source)];
      rows[static_cast<std::size_t>(j) * static_cast<std::size_t>(dst.width) + static_cast<std::size_t>(i)] = sum;
    }
  dst.texels.assign(static_cast<std::size_t>(dst.width) * static_cast<std::size_t>(dst.height), Vec3(0.0f));
  for (int j = 0; j < dst.height; ++j)
    for (int i = 0; i < dst.width; ++i) {
      Vec3 sum(0.0f);
      for (const BoxTap& t : taps_y[static_cast<std::size_t>(j)])
        sum += t.weight * rows[static_cast<std::size_t>(t.source) * static_cast<std::size_t>(dst.width) +
                               static_cast<std::size_t>(i)];
      dst.texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(dst.width) + static_cast<std::size_t>(i)] = sum;
    }
  return dst;
}

float height_of(Vec3 texel) { return (texel.r + texel.g + texel.b) * (1.0f / 3.0f); }

// The levels and weights GL_LINEAR_MIPMAP_LINEAR blends for λ (§8.14.3); level_b's weight is `blend`.
struct LevelPair {
  int level_a = 0, level_b = 0;
  float blend = 0.0f;
};
LevelPair levels_for(float lambda, int level_count) {
  const int last = level_count - 1;
  if (!(lambda > 0.0f)) return {};  // magnification (or no footprint): level 0
  if (lambda >= static_cast<float>(last)) return {last, last, 0.0f};
  const float d = std::floor(lambda);
  const int a = static_cast<int>(d);
  return {a, a + 1, lambda - d};
}

}  // namespace

Texture Texture::from_image(const Image& image, TextureEncoding encoding) {
  Texture t;
  if (image.width <= 0 || image.height <= 0) return t;
  MipLevel base;
  base.width = image.width;
  base.height = image.height;
  base.texels.resize(image.pixels.size());
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      Vec3 c = image.at(x, y);
      // Decode before filtering: averaging encoded values would darken every minified edge.
      if (encoding == TextureEncoding::srgb) c = Vec3(srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b));
      // Image row 0 is the top of the picture; texture row 0 is v = 0, the bottom.
      base.texels[static_cast<std::size_t>(image.height - 1 - y) * static_cast<std::size_t>(image.width) +
                  static_cast<std::size_t>(x)] = c;
    }
  t.levels_.push_back(std::move(base));
  while (t.levels_.back().width > 1 || t.levels_.back().height > 1) t.levels_.push_back(downsample(t.levels_.back()));
  return t;
}

Vec3 Texture::sample_nearest(Vec2 uv, int level, TextureWrap wrap) const {
  const MipLevel& l = levels_[static_cast<std::size_t>(level)];
  const float s = std::floor(uv.x * static_cast<float>(l.width)), t = std::floor(uv.y * static_cast<float>(l.height));
  if (!(std::abs(s) < 1e9f) || !(std::abs(t) < 1e9f)) return Vec3(0.0f);  // NaN or absurd coordinates
  return texel(level, static_cast<int>(s), static_cast<int>(t), wrap);
}

Vec3 Texture::sample_bilinear(Vec2 uv, int level, TextureWrap wrap) const {
  const MipLevel& l = levels_[static_cast<std::size_t>(level)];
  const float s = uv.x * static_cast<float>(l.width) - 0.5f, t = uv.y * static_cast<float>(l.height) - 0.5f;
  const float fs = std::floor(s), ft = std::floor(t);
  const float alpha = s - fs, beta = t - ft;
  // Far outside [0,1] the integer part would overflow an int; such coordinates are garbage anyway.
  if (!(std::abs(fs) < 1e9f) || !(std::abs(ft) < 1e9f)) return Vec3(0.0f);
  const int i0 = wrap_texel(static_cast<int>(fs), l.width, wrap), i1 = wrap_texel(static_cast<int>(fs) + 1, l.width, wrap);
  const int j0 = wrap_texel(static_cast<int>(ft), l.height, wrap), j1 = wrap_texel(static_cast<int>(ft) + 1, l.height, wrap);
  const auto at = [&](int i, int j) {
    return l.texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(l.width) + static_cast<std::size_t>(i)];
  };
  return (1.0f - beta) * ((1.0f - alpha) * at(i0, j0) + alpha * at(i1, j0)) +
         beta * ((1.0f - alpha) * at(i0, j1) + alpha * at(i1, j1));
}

float Texture::lod(const TextureFootprint& f) const {
  const float w = static_cast<float>(width()), h = static_cast<float>(height());
  const float rho_x = glm::length(Vec2(f.duv_dx.x * w, f.duv_dx.y * h));
  const float rho_y = glm::length(Vec2(f.duv_dy.x * w, f.duv_dy.y * h));
  const float rho = std::max(rho_x, rho_y);
  return rho > 0.0f ? std::log2(rho) : -std::numeric_limits<float>::infinity();
}

Vec3 Texture::sample_trilinear(Vec2 uv, const TextureFootprint& footprint, TextureWrap wrap) const {
  const LevelPair p = levels_for(lod(footprint), level_count());
  const Vec3 a = sample_bilinear(uv, p.level_a, wrap);
  if (p.blend == 0.0f) return a;
  return (1.0f - p.blend) * a + p.blend * sample_bilinear(uv, p.level_b, wrap);
}

Vec3 Texture::sample(Vec2 uv, const TextureFootprint& footprint, TextureWrap wrap, TextureFilter filter) const {
  switch (filter) {
    case TextureFilter::nearest: return sample_nearest(uv, 0, wrap);
    case TextureFilter::bilinear: return sample_bilinear(uv, 0, wrap);
    case TextureFilter::trilinear: break;
  }
  return sample_trilinear(uv, footprint, wrap);
}

Vec2 Texture::height_gradient_at(Vec2 uv, int level, TextureWrap wrap) const {
  const MipLevel& l = levels_[static_cast<std::size_t>(level)];
  const float du = 1.0f / static_cast<float>(l.width), dv = 1.0f / static_cast<float>(l.height);
  const float hu = height_of(sample_bilinear(uv + Vec2(du, 0.0f), level, wrap)) -
                   height_of(sample_bilinear(uv - Vec2(du, 0.0f), level, wrap));
  const float hv = height_of(sample_bilinear(uv + Vec2(0.0f, dv), level, wrap)) -
                   height_of(sample_bilinear(uv - Vec2(0.0f, dv), level, wrap));
  return Vec2(hu * (0.5f * static_cast<float>(l.width)), hv * (0.5f * static_cast<float>(l.height)));
}

Vec2 Texture::height_gradient(Vec2 uv, const TextureFootprint& footprint, TextureWrap wrap, TextureFilter filter) const {
  if (filter != TextureFilter::trilinear) return height_gradient_at(uv, 0, wrap);
  const LevelPair p = levels_for(lod(footprint), level_count());
  const Vec2 a = height_gradient_at(uv, p.level_a, wrap);
  if (p.blend == 0.0f) return a;
  return (1.0f - p.blend) * a + p.blend * height_gradient_at(uv, p.level_b, wrap);
}

}  // namespace shadelab
