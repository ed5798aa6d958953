// tools/plot.cpp — owns plot layout (panels, ticks, legends) and its two renderings, SVG and raster.
#include "shadelab/tools/plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "shadelab/tools/text.hpp"

namespace shadelab {
namespace {

constexpr float kLeft = 76, kRight = 18;  // margins of the axes box
constexpr float kTitleBand = 32;         // above each axes box: title and legend
constexpr float kTickBand = 24;          // below each axes box: the x tick labels
constexpr float kLabelBand = 30;         // below the last panel: the x axis label
constexpr int kTitleSize = 15, kTickSize = 12;
const Vec3 kInk{0.12f}, kGrid{0.88f}, kMuted{0.35f};

// 1, 2 or 5 × 10^k, the smallest at least `raw`.
double nice_step(double raw) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw * (1 - 1e-9)) return m * magnitude;
  return 10.0 * magnitude;
}

double step_of(double lo, double hi, int target) { return nice_step((hi - lo) / std::max(1, target - 1)); }

// A tick value with as many decimals as the step needs ("0.25", "100"), never "-0".
std::string tick_text(double v, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (std::fabs(v) < step * 1e-6) v = 0.0;
  return fmt::format("{:.{}f}", v, decimals);
}

struct Range {
  double lo, hi;
};

// The finite values of every series, with 0 included (radiance and its differences are read against 0),
// widened by 4 % and then to whole ticks.
Range value_range(const PlotPanel& panel) {
  double lo = 0.0, hi = 0.0;
  for (const PlotSeries& s : panel.series)
    for (double v : s.y)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (hi - lo < 1e-12) hi = lo + 1.0;
  // A little headroom, so that a curve's peak does not run along the frame.
  const double span = hi - lo;
  if (hi > 0) hi += 0.04 * span;
  if (lo < 0) lo -= 0.04 * span;
  const double step = step_of(lo, hi, 6);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

// A one-pixel line on a pixel's centre covers that pixel, not half of two: grid lines and frames snap.
float snap(float v) { return std::floor(v) + 0.5f; }

void frame(Drawing& d, float x0, float y0, float x1, float y1, Vec3 colour, float width) {
  x0 = snap(x0), y0 = snap(y0), x1 = snap(x1), y1 = snap(y1);
  d.lines.push_back({{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}}, colour, width});
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo)) return {lo};
  const double step = step_of(lo, hi, target);
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k += 1.0)
    ticks.push_back(k * step + 0.0);  // + 0.0: never −0
  return ticks;
}

Drawing layout_plot(const Plot& plot) {
  Drawing d;
  d.width = plot.width;
  d.height = static_cast<int>(plot.panels.size()) * plot.panel_height + static_cast<int>(kLabelBand);
  const double x_lo = plot.x.empty() ? 0.0 : plot.x.front();
  const double x_hi = plot.x.size() < 2 ? x_lo + 1.0 : plot.x.back();
  const float box_x0 = kLeft, box_x1 = static_cast<float>(plot.width) - kRight;
  auto px = [&](double x) { return box_x0 + static_cast<float>((x - x_lo) / (x_hi - x_lo)) * (box_x1 - box_x0); };
  const std::vector<double> x_ticks = nice_ticks(x_lo, x_hi, 9);
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;

  for (std::size_t p = 0; p < plot.panels.size(); ++p) {
    const PlotPanel& panel = plot.panels[p];
    const float top = static_cast<float>(p) * static_cast<float>(plot.panel_height);
    const float box_y0 = top + kTitleBand, box_y1 = top + static_cast<float>(plot.panel_height) - kTickBand;
    const Range r = value_range(panel);
    auto py = [&](double v) { return box_y1 - static_cast<float>((v - r.lo) / (r.hi - r.lo)) * (box_y1 - box_y0); };

    // Grid and tick labels.
    const std::vector<double> y_ticks = nice_ticks(r.lo, r.hi, 6);
    const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
    for (double t : y_ticks) {
      const float y = snap(py(t));
      d.lines.push_back({{{box_x0, y}, {box_x1, y}}, std::fabs(t) < y_step * 1e-6 ? Vec3(0.6f) : kGrid, 1.0f});
      d.lines.push_back({{{box_x0 - 5, y}, {box_x0, y}}, kInk, 1.0f});
      d.texts.push_back({box_x0 - 8, py(t) - static_cast<float>(text_height(kTickSize)) / 2, tick_text(t, y_step), kTickSize,
                         kInk, TextAnchor::end});
    }
    for (double t : x_ticks) {
      const float x = snap(px(t));
      d.lines.push_back({{{x, box_y0}, {x, box_y1}}, kGrid, 1.0f});
      d.lines.push_back({{{x, box_y1}, {x, box_y1 + 5}}, kInk, 1.0f});
      d.texts.push_back({px(t), box_y1 + 6, tick_text(t, x_step), kTickSize, kInk, TextAnchor::middle});
    }

    // The curves, broken where a value is missing.
    for (const PlotSeries& s : panel.series) {
      DrawnLine line{{}, s.colour, s.width};
      for (std::size_t i = 0; i < s.y.size() && i < plot.x.size(); ++i) {
        if (!std::isfinite(s.y[i])) {
          if (line.points.size() > 1) d.lines.push_back(line);
          line.points.clear();
          continue;
        }
        line.points.push_back({px(plot.x[i]), py(s.y[i])});
      }
      if (!line.points.empty()) d.lines.push_back(std::move(line));
    }
    frame(d, box_x0, box_y0, box_x1, box_y1, kMuted, 1.0f);

    // Title on the left, legend on the right, both above the box.
    const float text_y = top + (kTitleBand - static_cast<float>(text_height(kTitleSize))) / 2;
    int legend = 0;
    for (const PlotSeries& s : panel.series) legend += text_width(s.name, kTickSize) + 36;
    d.texts.push_back({box_x0, text_y, fit_text(panel.title, kTitleSize, static_cast<int>(box_x1 - box_x0) - legend - 12),
                       kTitleSize, kInk, TextAnchor::start});
    float right = box_x1;
    for (auto s = panel.series.rbegin(); s != panel.series.rend(); ++s) {
      right -= static_cast<float>(text_width(s->name, kTickSize));
      d.texts.push_back({right, text_y + 2, s->name, kTickSize, kInk, TextAnchor::start});
      const float mid = text_y + 2 + static_cast<float>(text_height(kTickSize)) / 2;
      d.lines.push_back({{{right - 24, mid}, {right - 5, mid}}, s->colour, 3.0f});
      right -= 36;
    }
  }
  d.texts.push_back({(box_x0 + box_x1) / 2, static_cast<float>(d.height) - kLabelBand + 2, plot.x_label, kTitleSize, kInk,
                     TextAnchor::middle});
  return d;
}

namespace {

std::string svg_colour(Vec3 c) {
  auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return fmt::format("rgb({},{},{})", byte(c.x), byte(c.y), byte(c.z));
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// DejaVu Sans's ascender is 1901/2048 of the em: SVG places text by its baseline, the Drawing by the top
// of the line box.
constexpr float kAscender = 1901.0f / 2048.0f;

}  // namespace

std::string to_svg(const Drawing& d) {
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\">\n"
      "<rect x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\" fill=\"{2}\"/>\n",
      d.width, d.height, svg_colour(d.background));
  for (const DrawnRect& r : d.rects)
    out += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\"/>\n", r.x, r.y, r.w,
                       r.h, svg_colour(r.colour));
  for (const DrawnLine& l : d.lines) {
    out += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2f}\" stroke-linejoin=\"round\" "
                       "stroke-linecap=\"round\" points=\"",
                       svg_colour(l.colour), l.width);
    for (std::size_t i = 0; i < l.points.size(); ++i)
      out += fmt::format("{}{:.2f},{:.2f}", i ? " " : "", l.points[i].x, l.points[i].y);
    out += "\"/>\n";
  }
  for (const DrawnText& t : d.texts) {
    const char* anchor = t.anchor == TextAnchor::start ? "start" : t.anchor == TextAnchor::middle ? "middle" : "end";
    out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-family=\"DejaVu Sans, Verdana, sans-serif\" "
                       "font-size=\"{}\" fill=\"{}\" text-anchor=\"{}\">{}</text>\n",
                       t.x, t.y + kAscender * static_cast<float>(t.size), t.size, svg_colour(t.colour), anchor,
                       xml_escape(t.text));
  }
  out += "</svg>\n";
  return out;
}

namespace {

// Distance from p to the segment ab.
float segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

// A polyline of width w covers a pixel by clamp(w/2 + ½ − d, 0, 1), d the distance from the pixel's centre
// to the nearest segment: one pixel of anti-aliasing ramp. The coverage of the whole line is taken first
// (the maximum over its segments), so that its joints are not blended twice.
void draw_line(Image& image, std::vector<float>& coverage, const DrawnLine& line) {
  if (line.points.empty()) return;
  const float reach = line.width / 2 + 1;
  float lo_x = 1e30f, lo_y = 1e30f, hi_x = -1e30f, hi_y = -1e30f;
  for (const Vec2& p : line.points) lo_x = std::min(lo_x, p.x), lo_y = std::min(lo_y, p.y), hi_x = std::max(hi_x, p.x), hi_y = std::max(hi_y, p.y);
  const int x0 = std::max(0, static_cast<int>(std::floor(lo_x - reach))), x1 = std::min(image.width - 1, static_cast<int>(std::ceil(hi_x + reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo_y - reach))), y1 = std::min(image.height - 1, static_cast<int>(std::ceil(hi_y + reach)));
  if (x0 > x1 || y0 > y1) return;
  const std::size_t n = line.points.size();
  for (std::size_t s = 0; s < std::max<std::size_t>(1, n - 1); ++s) {
    const Vec2 a = line.points[s], b = line.points[std::min(s + 1, n - 1)];
    const int sx0 = std::max(x0, static_cast<int>(std::floor(std::min(a.x, b.x) - reach)));
    const int sx1 = std::min(x1, static_cast<int>(std::ceil(std::max(a.x, b.x) + reach)));
    const int sy0 = std::max(y0, static_cast<int>(std::floor(std::min(a.y, b.y) - reach)));
    const int sy1 = std::min(y1, static_cast<int>(std::ceil(std::max(a.y, b.y) + reach)));
    for (int y = sy0; y <= sy1; ++y)
      for (int x = sx0; x <= sx1; ++x) {
        const float d = segment_distance({x + 0.5f, y + 0.5f}, a, b);
        const float c = std::clamp(line.width / 2 + 0.5f - d, 0.0f, 1.0f);
        float& slot = coverage[image.index(x, y)];
        slot = std::max(slot, c);
      }
  }
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      float& c = coverage[image.index(x, y)];
      if (c > 0) image.at(x, y) += c * (line.colour - image.at(x, y));
      c = 0;
    }
}

}  // namespace

Image rasterize(const Drawing& d) {
  Image image(d.width, d.height, d.background);
  for (const DrawnRect& r : d.rects)
    for (int y = std::max(0, static_cast<int>(std::lround(r.y))); y < std::min(d.height, static_cast<int>(std::lround(r.y + r.h))); ++y)
      for (int x = std::max(0, static_cast<int>(std::lround(r.x))); x < std::min(d.width, static_cast<int>(std::lround(r.x + r.w))); ++x)
        image.at(x, y) = r.colour;
  std::vector<float> coverage(image.pixels.size(), 0.0f);
  for (const DrawnLine& l : d.lines) draw_line(image, coverage, l);
  for (const DrawnText& t : d.texts) {
    int x = static_cast<int>(std::lround(t.x));
    if (t.anchor != TextAnchor::start) {
      const int w = text_width(t.text, t.size);
      x -= t.anchor == TextAnchor::middle ? w / 2 : w;
    }
    draw_text(image, x, static_cast<int>(std::lround(t.y)), t.text, t.size, t.colour);
  }
  return image;
}

}  // namespace shadelab
