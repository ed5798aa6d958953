#include "shadelab/tools/sheet.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <stb_easy_font.h>

#include "shadelab/render/renderer.hpp"

namespace shadelab {

void draw_label(Image& image, int x, int y, const char* text, int scale, Vec3 colour) {
  // stb_easy_font emits axis-aligned quads (4 vertices of 16 bytes: x, y, z, colour); fill each one.
  std::vector<float> buffer(16 * 1024);  // 16 floats per quad
  const int quads = stb_easy_font_print(0.0f, 0.0f, const_cast<char*>(text), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size() * sizeof(float)));
  for (int q = 0; q < quads; ++q) {
    const float* v = buffer.data() + 16 * q;
    const int x0 = x + static_cast<int>(v[0]) * scale, y0 = y + static_cast<int>(v[1]) * scale;
    const int x1 = x + static_cast<int>(v[8]) * scale, y1 = y + static_cast<int>(v[9]) * scale;
    for (int py = std::max(0, y0); py < std::min(image.height, y1); ++py)
      for (int px = std::max(0, x0); px < std::min(image.width, x1); ++px) image.at(px, py) = colour;
  }
}

int label_width(const std::string& text, int scale) {
  return stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
}

std::string fit_label(const std::string& text, int scale, int width) {
  if (label_width(text, scale) <= width) return text;
  std::string shortened = text;
  while (!shortened.empty() && label_width(shortened + "...", scale) > width) shortened.pop_back();
  return shortened + "...";
}

namespace {

std::string cell_label(LightingModel lighting, ShadingModel shading) {
  return std::string(to_string(lighting)) + " / " + std::string(to_string(shading));
}

constexpr int kLabelMargin = 6;  // pixels left of each label (and kept free on its right)

// One font size for every label of the sheet: twice the font's own size where every label fits its cell
// at that size (and the label band is tall enough), else its own size; a label still too long is
// shortened with "...", never drawn smaller than the others.
int label_scale(const SheetLayout& layout, int cell_w) {
  if (layout.label_height < 18) return 1;
  for (LightingModel l : layout.lighting)
    for (ShadingModel s : layout.shading)
      if (label_width(cell_label(l, s), 2) > cell_w - 2 * kLabelMargin) return 1;
  return 2;
}

}  // namespace

Image make_comparison_sheet(const Scene& scene, const RenderSettings& settings, const SheetLayout& layout) {
  const int cell_w = settings.width, cell_h = settings.height, label_h = layout.label_height;
  const int columns = static_cast<int>(layout.shading.size());
  const int rows = static_cast<int>(layout.lighting.size());
  const int scale = label_scale(layout, cell_w);
  Image sheet(columns * cell_w, rows * (cell_h + label_h), Vec3(0.02f));
  Renderer renderer(scene);  // one preparation (BVH, shadow maps, textures) for every cell
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      RenderSettings cell = settings;
      cell.lighting = layout.lighting[static_cast<std::size_t>(r)];
      cell.shading = layout.shading[static_cast<std::size_t>(c)];
      const Image image = renderer.render(cell);
      const int ox = c * cell_w, oy = r * (cell_h + label_h) + label_h;
      for (int y = 0; y < cell_h; ++y)
        for (int x = 0; x < cell_w; ++x) sheet.at(ox + x, oy + y) = image.at(x, y);
      const std::string label = fit_label(cell_label(cell.lighting, cell.shading), scale, cell_w - 2 * kLabelMargin);
      draw_label(sheet, ox + kLabelMargin, oy - label_h + (label_h - 7 * scale) / 2, label.c_str(), scale, Vec3(1.0f));
    }
  }
  return sheet;
}

}  // namespace shadelab
