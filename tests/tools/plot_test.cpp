// tests/tools/plot_test.cpp — plot layout (ticks), its SVG, and its rasterisation (lines and text).
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "shadelab/tools/plot.hpp"
#include "shadelab/tools/text.hpp"

namespace shadelab {
namespace {

void expect_ticks(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_NEAR(actual[i], expected[i], 1e-12) << i;
}

TEST(Plot, NiceTicksAreMultiplesOfOneTwoOrFive) {
  expect_ticks(nice_ticks(0.0, 1.0, 6), {0.0, 0.2, 0.4, 0.6, 0.8, 1.0});
  expect_ticks(nice_ticks(0.0, 639.0, 9), {0, 100, 200, 300, 400, 500, 600});
  expect_ticks(nice_ticks(-0.2, 0.2, 5), {-0.2, -0.1, 0.0, 0.1, 0.2});
  expect_ticks(nice_ticks(0.0, 0.037, 5), {0.0, 0.01, 0.02, 0.03});
}

Plot one_panel() {
  Plot plot;
  plot.x = {0, 1, 2, 3, 4};
  plot.width = 300;
  plot.panel_height = 200;
  plot.x_label = "x & y";
  plot.panels.push_back({"title <1>", {{"flat", Vec3(1, 0, 0), {0.5, 0.5, 0.5, 0.5, 0.5}, 3.0f}}});
  return plot;
}

TEST(Plot, SvgIsOneDocumentWithEscapedText) {
  const std::string svg = to_svg(layout_plot(one_panel()));
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("title &lt;1&gt;"), std::string::npos);
  EXPECT_NE(svg.find("x &amp; y"), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"rgb(255,0,0)\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

// A constant series draws one horizontal red line across the axes box at the height of its value; the
// plot's text is drawn in its dark ink.
TEST(Plot, RasterDrawsTheCurveWhereItsValueIs) {
  const Drawing d = layout_plot(one_panel());
  const Image image = rasterize(d);
  EXPECT_EQ(image.width, 300);
  EXPECT_EQ(image.height, d.height);
  const auto curve = std::find_if(d.lines.begin(), d.lines.end(), [](const DrawnLine& l) { return l.colour == Vec3(1, 0, 0) && l.points.size() == 5; });
  ASSERT_NE(curve, d.lines.end());
  const float y = curve->points[0].y;
  const int mid_x = static_cast<int>((curve->points[0].x + curve->points[4].x) / 2) + 7;  // off the grid line of x = 2
  const Vec3 on = image.at(mid_x, static_cast<int>(y));
  EXPECT_GT(on.x, 0.9f);
  EXPECT_LT(on.y, 0.1f);
  EXPECT_EQ(image.at(mid_x, static_cast<int>(y) + 4), Vec3(1.0f)) << "a 3-pixel line covers nothing 4 pixels away";
  int dark = 0;
  for (const Vec3& p : image.pixels) dark += p.x < 0.5f && p.y < 0.5f && p.z < 0.5f;
  EXPECT_GT(dark, 100) << "tick labels, titles and the frame are drawn";
}

TEST(Text, DrawsInsideItsBoxAndMeasuresWhatItDraws) {
  Image image(200, 40, Vec3(0.0f));
  const std::string text = "Gouraud \u00B7 Phong";
  draw_text(image, 10, 5, text, 16, Vec3(1.0f));
  int lo_x = 1000, hi_x = -1, lo_y = 1000, hi_y = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y).x > 0.0f) lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  ASSERT_GE(hi_x, 0) << "something is drawn";
  const int width = text_width(text, 16);
  EXPECT_GE(lo_x, 10);
  EXPECT_LE(hi_x, 10 + width + 1);
  EXPECT_GT(hi_x - lo_x, width / 2);
  EXPECT_GE(lo_y, 5);
  EXPECT_LT(hi_y, 5 + text_height(16));
  EXPECT_GT(text_width(text, 32), text_width(text, 16) * 3 / 2) << "a bigger size is wider";
  EXPECT_LE(text_width(fit_text("a long label for a small tile", 16, 60), 16), 60);
  EXPECT_EQ(fit_text("fits", 16, 200), "fits");
}

TEST(Text, TheRealFontIsUsedWhereInstalled) {
  if (font_path() != kDefaultFontPath) GTEST_SKIP() << "SHADELAB_FONT chooses another font";
  EXPECT_TRUE(real_font_available()) << "install fonts-dejavu-core (scripts/install-deps.sh)";
  // Anti-aliased: some pixels are partly covered, which the bitmap font never does.
  Image image(120, 30, Vec3(0.0f));
  draw_text(image, 2, 2, "shading", 18, Vec3(1.0f));
  const bool partial = std::any_of(image.pixels.begin(), image.pixels.end(), [](const Vec3& p) { return p.x > 0.05f && p.x < 0.95f; });
  EXPECT_TRUE(partial);
}

}  // namespace
}  // namespace shadelab
