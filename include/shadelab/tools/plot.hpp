// shadelab/tools/plot.hpp — line plots with axes, ticks and labels, as SVG text or as a picture.
//
// Owns: laying out panels of curves over one shared x axis (nice tick steps, legends, titles) into a
// Drawing — lines, rectangles and text in pixel coordinates — and the two ways out of it: SVG written
// by hand, and rasterisation into an Image (anti-aliased lines, text through tools/text.hpp). Both
// draw the same Drawing, so the SVG and the PNG of a plot agree. Must not touch: what is plotted
// (profiles fill the series).
#pragma once

#include <string>
#include <vector>

#include "shadelab/image/image.hpp"

namespace shadelab {

struct PlotSeries {
  std::string name;     // in the panel's legend
  Vec3 colour;          // display values (sRGB), 0..1
  std::vector<double> y;  // one per x; NaN = no value there (the line breaks)
  float width = 2.0f;   // stroke width in pixels
};

struct PlotPanel {
  std::string title;  // above the panel, left
  std::vector<PlotSeries> series;
};

struct Plot {
  std::vector<double> x;  // shared by every panel
  std::string x_label;    // under the last panel
  std::vector<PlotPanel> panels;
  int width = 800;
  int panel_height = 240;  // of one panel's axes box and its labels
};

struct DrawnLine {
  std::vector<Vec2> points;  // a polyline
  Vec3 colour;
  float width;
};
struct DrawnRect {
  float x, y, w, h;
  Vec3 colour;
};
enum class TextAnchor { start, middle, end };
struct DrawnText {
  float x, y;  // y = top of the line box; x as the anchor says
  std::string text;
  int size;
  Vec3 colour;
  TextAnchor anchor = TextAnchor::start;
};
// What a plot draws, in pixels (y down), in display colours.
struct Drawing {
  int width = 0, height = 0;
  Vec3 background{1.0f};
  std::vector<DrawnRect> rects;  // drawn first
  std::vector<DrawnLine> lines;  // then these, in order
  std::vector<DrawnText> texts;  // then these
};

// Tick positions for [lo, hi]: multiples of a step of 1, 2 or 5 × 10^k giving about `target` ticks.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

Drawing layout_plot(const Plot& plot);
// The drawing as a standalone SVG 1.1 document.
std::string to_svg(const Drawing& drawing);
// The drawing as an Image of display values (write it with the linear encoding to keep them).
Image rasterize(const Drawing& drawing);

}  // namespace shadelab
