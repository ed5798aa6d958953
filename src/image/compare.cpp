// image/compare.cpp — owns the image difference metrics used by golden tests and by the
// back-end agreement tests. Colour channels only: alpha (coverage) is not compared.
#include "shadelab/image/compare.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace shadelab {
namespace {

void require_same_size(const Image& a, const Image& b, const char* what) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size())
    throw std::invalid_argument(std::string(what) + ": image sizes differ (" + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                                std::to_string(b.height) + ")");
}

// |a − b|, where a NaN on one side only is an infinite difference (a broken pixel must never pass a
// tolerance) and NaN on both sides counts as equal.
float channel_difference(float a, float b) {
  const bool nan_a = std::isnan(a), nan_b = std::isnan(b);
  if (nan_a || nan_b) return nan_a == nan_b ? 0.0f : std::numeric_limits<float>::infinity();
  if (a == b) return 0.0f;  // equal infinities would otherwise give NaN
  return std::fabs(a - b);
}

}  // namespace

ImageDifference compare_images(const Image& a, const Image& b, float tolerance) {
  require_same_size(a, b, "compare_images");
  ImageDifference d;
  double sum = 0.0, squares = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    bool over = false;
    for (int c = 0; c < 3; ++c) {
      const float diff = channel_difference(a.pixels[i][c], b.pixels[i][c]);
      sum += diff;
      squares += static_cast<double>(diff) * diff;
      if (diff > d.max_abs) d.max_abs = diff;
      if (diff > tolerance) over = true;
    }
    if (over) ++d.pixels_over;
  }
  if (!a.pixels.empty()) {
    d.mean_abs = sum / (3.0 * static_cast<double>(a.pixels.size()));
    d.fraction_over = static_cast<double>(d.pixels_over) / static_cast<double>(a.pixels.size());
    d.rmse = std::sqrt(squares / (3.0 * static_cast<double>(a.pixels.size())));
  }
  return d;
}

double psnr(double rmse, double peak) {
  if (rmse == 0.0) return std::numeric_limits<double>::infinity();
  return 20.0 * std::log10(peak / rmse);
}

Image difference_image(const Image& a, const Image& b, float gain) {
  require_same_size(a, b, "difference_image");
  Image out(a.width, a.height);
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) out.pixels[i][c] = gain * channel_difference(a.pixels[i][c], b.pixels[i][c]);
  return out;
}

}  // namespace shadelab
