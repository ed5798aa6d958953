// shadelab/image/encode.hpp — from linear radiance to the numbers stored in a file.
#pragma once

#include <cstdint>
#include <optional>

#include "shadelab/image/image.hpp"

namespace shadelab {

enum class OutputEncoding {
  srgb,    // IEC 61966-2-1 transfer curve, for display
  linear,  // the values as computed (clamped to [0,1] only where the format requires it)
};

struct EncodeSettings {
  float exposure = 0.0f;  // photographic stops: values are scaled by 2^exposure
  // Not given: the file decides — srgb for 8-bit formats (PNG, PPM), linear for float formats (PFM,
  // EXR), as OpenEXR and every physically based renderer take them (write_image resolves it).
  std::optional<OutputEncoding> encoding;
};

// sRGB opto-electronic transfer function for c in [0,1].
float linear_to_srgb(float c);
// Its inverse, for decoding colour textures.
float srgb_to_linear(float c);

// An 8-bit channel is round(255·c) of the clamped value c (round to nearest), as OpenGL writes its
// framebuffer.
std::uint8_t quantize_8bit(float c);

// Exposure and (for srgb) the transfer curve applied to every pixel; still float, not clamped. An
// encoding left to the file is taken as srgb here (for display): resolve it first where a file is known.
Image apply_encoding(const Image& linear, const EncodeSettings& settings);

}  // namespace shadelab
