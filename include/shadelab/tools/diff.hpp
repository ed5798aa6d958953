// shadelab/tools/diff.hpp — a difference image a person can read: |a − b| in false colour with a scale.
//
// Owns: the colour map (viridis) and the diff picture's layout (the map of the error, a scale bar
// under it with labelled ticks). The numbers (RMSE, PSNR, max) are image/compare.hpp's.
#pragma once

#include "shadelab/image/image.hpp"

namespace shadelab {

// Matplotlib's viridis (van der Walt & Smith 2015) at t in [0,1]: piecewise linear through nine of its
// 256 entries, in display (sRGB) values. Perceptually uniform, readable in grey and by colour-blind readers.
Vec3 viridis(float t);

// The largest channel difference of each pixel, e = max_c |a_c − b_c|, mapped by viridis(e / scale),
// above a scale bar from 0 to `scale` with ticks and the caption "|a − b|, max over channels". Display
// values: write the picture with the linear encoding. The images must have the same size.
Image false_colour_difference(const Image& a, const Image& b, float scale);

}  // namespace shadelab
