// image/encode.cpp — owns the way from linear radiance to stored numbers: exposure, the sRGB
// transfer curve (IEC 61966-2-1) and 8-bit quantisation. Nothing here knows about file formats.
#include "shadelab/image/encode.hpp"

#include <algorithm>
#include <cmath>

#include "shadelab/core/parallel.hpp"

namespace shadelab {
namespace {

// IEC 61966-2-1: the linear segment below this value, the power law above it.
constexpr float kLinearLimit = 0.0031308f;
constexpr float kEncodedLimit = 0.04045f;

}  // namespace

// C = 12.92·c for c ≤ 0.0031308, else 1.055·c^(1/2.4) − 0.055.
//
// Outside [0,1] the curve is extended the way scRGB and the "extended sRGB" colour spaces do it:
// the same power law above 1 (continuous and increasing, so a float .pfm/.exr keeps highlights
// ordered and decodes back exactly with srgb_to_linear), and mirrored for negative values,
// C(−c) = −C(c). NaN stays NaN (quantize_8bit turns it into 0).
float linear_to_srgb(float c) {
  if (std::isnan(c)) return c;
  const float magnitude = std::fabs(c);
  const float encoded = magnitude <= kLinearLimit ? 12.92f * magnitude
                                                  : 1.055f * std::pow(magnitude, 1.0f / 2.4f) - 0.055f;
  return std::signbit(c) ? -encoded : encoded;
}

// c = C/12.92 for C ≤ 0.04045, else ((C + 0.055)/1.055)^2.4; extended like linear_to_srgb.
float srgb_to_linear(float c) {
  if (std::isnan(c)) return c;
  const float magnitude = std::fabs(c);
  const float decoded = magnitude <= kEncodedLimit ? magnitude / 12.92f
                                                   : std::pow((magnitude + 0.055f) / 1.055f, 2.4f);
  return std::signbit(c) ? -decoded : decoded;
}

// round(255·clamp(c, 0, 1)); NaN → 0 so that a broken pixel shows as black rather than undefined.
std::uint8_t quantize_8bit(float c) {
  if (!(c > 0.0f)) return 0;  // also catches NaN
  if (c >= 1.0f) return 255;
  return static_cast<std::uint8_t>(std::lround(255.0f * c));
}

Image apply_encoding(const Image& linear, const EncodeSettings& settings) {
  Image out;  // not a copy of `linear`: every pixel is written below, on every core
  out.width = linear.width;
  out.height = linear.height;
  out.pixels.resize(linear.pixels.size());
  out.alpha = linear.alpha;
  const float gain = std::exp2(settings.exposure);
  const bool srgb = settings.encoding.value_or(OutputEncoding::srgb) == OutputEncoding::srgb;
  // Pixels are independent: blocks of them on every core (the curve's pow is most of a PNG's cost).
  constexpr std::size_t kPixelsPerItem = 1 << 14;
  parallel_for((out.pixels.size() + kPixelsPerItem - 1) / kPixelsPerItem, 0, [&](std::size_t item) {
    const std::size_t end = std::min(out.pixels.size(), (item + 1) * kPixelsPerItem);
    for (std::size_t i = item * kPixelsPerItem; i < end; ++i) {
      Vec3 p = linear.pixels[i];
      if (gain != 1.0f) p *= gain;
      if (srgb)
        p = Vec3(linear_to_srgb(p.x), linear_to_srgb(p.y), linear_to_srgb(p.z));
      out.pixels[i] = p;
    }
  });
  // Alpha is coverage, not light: neither exposure nor the transfer curve applies to it.
  return out;
}

}  // namespace shadelab
