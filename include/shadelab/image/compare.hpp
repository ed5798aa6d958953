// shadelab/image/compare.hpp — image difference metrics for golden tests and back-end agreement.
#pragma once

#include "shadelab/image/image.hpp"

namespace shadelab {

struct ImageDifference {
  float max_abs = 0.0f;              // largest |a - b| over all channels
  double mean_abs = 0.0;             // mean |a - b| over all channels
  double fraction_over = 0.0;        // fraction of pixels with some channel over `tolerance`
  long pixels_over = 0;
  // RMSE = sqrt(Σ (a − b)² / 3N) over the N pixels' three channels (infinite where a NaN meets a number).
  double rmse = 0.0;
};

// Peak signal-to-noise ratio in dB for values on a 0..peak scale: PSNR = 20·log10(peak / RMSE)
// (infinite for identical images).
double psnr(double rmse, double peak = 1.0);

// Compares two images of the same size (throws std::invalid_argument otherwise).
ImageDifference compare_images(const Image& a, const Image& b, float tolerance);

// |a - b| per channel, scaled by `gain`, for a diff image a person can look at.
Image difference_image(const Image& a, const Image& b, float gain = 1.0f);

}  // namespace shadelab
