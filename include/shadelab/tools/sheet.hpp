// shadelab/tools/sheet.hpp — comparison sheets: one scene under several lighting and shading models.
#pragma once

#include <string>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

struct SheetLayout {
  std::vector<LightingModel> lighting;  // one row each
  std::vector<ShadingModel> shading;    // one column each
  int label_height = 20;                // pixels above each cell for its "lighting / shading" label
};

// Renders the scene once per (lighting, shading) pair with `settings` (its width and height are the
// size of one cell) and lays the renders out in a labelled grid, rows = lighting, columns = shading.
// The result is linear like any render; labels are drawn in white on the sheet's dark margin.
Image make_comparison_sheet(const Scene& scene, const RenderSettings& settings, const SheetLayout& layout);

// Draws `text` with its top-left corner at (x, y), `scale` pixels per font unit, in `colour`.
void draw_label(Image& image, int x, int y, const char* text, int scale, Vec3 colour);
// The width in pixels of `text` drawn at `scale`.
int label_width(const std::string& text, int scale);
// `text`, or as much of it as fits `width` pixels at `scale` followed by "...".
std::string fit_label(const std::string& text, int scale, int width);

}  // namespace shadelab
