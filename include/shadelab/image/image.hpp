// shadelab/image/image.hpp — the linear float RGB image every renderer writes.
//
// Owns: pixels in linear radiance (row 0 is the top of the picture) and an optional coverage (alpha)
// channel. Exposure, tone mapping, clamping and sRGB encoding happen only on the way out (encode.hpp).
#pragma once

#include <cstddef>
#include <vector>

#include "shadelab/core/math.hpp"

namespace shadelab {

// A pixel of an image: column x from the left, row y from the top.
struct PixelCoord {
  int x = 0;
  int y = 0;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<Vec3> pixels;  // row-major, row 0 = top
  std::vector<float> alpha;  // empty = opaque everywhere; else one coverage value in [0,1] per pixel

  Image() = default;
  Image(int w, int h, Vec3 fill = Vec3(0.0f))
      : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}

  Vec3& at(int x, int y) { return pixels[index(x, y)]; }
  const Vec3& at(int x, int y) const { return pixels[index(x, y)]; }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }
  bool empty() const { return pixels.empty(); }
  bool has_alpha() const { return !alpha.empty(); }
};

}  // namespace shadelab
