// tools/diff.cpp — owns the false-colour difference picture and its scale bar.
#include "shadelab/tools/diff.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "shadelab/tools/plot.hpp"
#include "shadelab/tools/text.hpp"

namespace shadelab {

Vec3 viridis(float t) {
  // Entries 0, 32, 64, ..., 224 and 255 of matplotlib's 256-entry table.
  static constexpr std::array<int, 9> kIndex{0, 32, 64, 96, 128, 160, 192, 224, 255};
  static const std::array<Vec3, 9> kColour{Vec3(0.267004f, 0.004874f, 0.329415f), Vec3(0.282623f, 0.140926f, 0.457517f),
                                           Vec3(0.229739f, 0.322361f, 0.545706f), Vec3(0.172719f, 0.448791f, 0.557885f),
                                           Vec3(0.127568f, 0.566949f, 0.550556f), Vec3(0.157851f, 0.683765f, 0.501686f),
                                           Vec3(0.369214f, 0.788888f, 0.382914f), Vec3(0.678489f, 0.863742f, 0.189503f),
                                           Vec3(0.993248f, 0.906157f, 0.143936f)};
  const float u = std::isnan(t) ? 1.0f : std::clamp(t, 0.0f, 1.0f) * 255.0f;
  std::size_t k = 0;
  while (k + 2 < kIndex.size() && u > static_cast<float>(kIndex[k + 1])) ++k;
  const float f = (u - static_cast<float>(kIndex[k])) / static_cast<float>(kIndex[k + 1] - kIndex[k]);
  return kColour[k] + f * (kColour[k + 1] - kColour[k]);
}

Image false_colour_difference(const Image& a, const Image& b, float scale) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("false_colour_difference: sizes differ");
  constexpr int kBand = 64, kPad = 12, kBarHeight = 12, kSize = 12;
  const int width = std::max(a.width, 300);
  Image out(width, a.height + kBand, Vec3(1.0f));
  const float s = scale > 0 ? scale : 1.0f;
  const int left = (width - a.width) / 2;  // the map centred over the scale bar
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      float e = 0.0f;
      for (int c = 0; c < 3; ++c) {
        const float pa = a.at(x, y)[c], pb = b.at(x, y)[c];
        const bool nan_a = std::isnan(pa), nan_b = std::isnan(pb);
        const float d = nan_a || nan_b ? (nan_a == nan_b ? 0.0f : INFINITY) : pa == pb ? 0.0f : std::fabs(pa - pb);
        e = std::max(e, d);
      }
      out.at(left + x, y) = viridis(e / s);
    }
  // The scale bar: viridis from 0 to `scale`, ticks at nice values, the caption on its right.
  const int bar_x0 = kPad, bar_x1 = width - kPad, bar_y = a.height + 8;
  for (int x = bar_x0; x < bar_x1; ++x) {
    const Vec3 c = viridis(static_cast<float>(x - bar_x0) / static_cast<float>(bar_x1 - 1 - bar_x0));
    for (int y = bar_y; y < bar_y + kBarHeight; ++y) out.at(x, y) = c;
  }
  const std::vector<double> ticks = nice_ticks(0.0, s, 5);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : s;
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  for (double t : ticks) {
    const int x = bar_x0 + static_cast<int>(std::lround(t / s * (bar_x1 - 1 - bar_x0)));
    for (int y = bar_y + kBarHeight; y < bar_y + kBarHeight + 4; ++y) out.at(x, y) = Vec3(0.1f);
    const std::string label = fmt::format("{:.{}f}", t, decimals);
    const int w = text_width(label, kSize);
    draw_text(out, std::clamp(x - w / 2, 0, width - w), bar_y + kBarHeight + 4, label, kSize, Vec3(0.1f));
  }
  const std::string caption = "|a \u2212 b|, largest channel";
  draw_text(out, kPad, bar_y + kBarHeight + 6 + text_height(kSize), caption, kSize, Vec3(0.1f));
  return out;
}

}  // namespace shadelab
