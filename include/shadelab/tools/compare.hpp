// shadelab/tools/compare.hpp — contact sheets: one scene rendered along several axes of settings.
//
// Owns: the axes (lighting, shading, back end, and `--vary` edits of materials and lights), the grid
// they span, and the labelled sheet. Each tile is, pixel for pixel, render(tile_scene, tile_settings)
// of its own settings: the sheet only places the renders and writes labels outside them. Must not
// touch: rendering itself (render/), the font (text.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

// One value of an axis: its label and the edit that makes it.
struct AxisValue {
  std::string label;
  std::function<void(Scene&, RenderSettings&)> apply;
};

struct CompareAxis {
  std::string name;  // "lighting", "material.shininess", ...
  std::vector<AxisValue> values;
  bool edits_materials = false, edits_lights = false;  // what a prepared Renderer must be told
};

CompareAxis lighting_axis(const std::vector<LightingModel>& models);
CompareAxis shading_axis(const std::vector<ShadingModel>& models);
CompareAxis backend_axis(const std::vector<Backend>& backends);

// `--vary TARGET.FIELD=VALUES` for `scene`:
//   TARGET  material (every material) | material[i] | light[i]   (i from 0, in the scene's order)
//   FIELD   material: shininess (a number), ambient, diffuse, specular, emission (R,G,B), set on both sides;
//           light: position (X,Y,Z), direction (X,Y,Z), color (R,G,B), power, intensity (numbers)
//   VALUES  numbers separated by commas (shininess=5,20,80); triples separated by semicolons, their
//           components by commas (position=0,4,2;3,4,2).
// Throws InputError (flag "--vary") naming what is wrong: the syntax, an index out of range, a field the
// light's type does not have.
CompareAxis parse_vary(const std::string& spec, const Scene& scene);

// Rows are the first axis's values and columns the second's; with one axis, one row; with more than
// two, the axes after the first are flattened into the columns (the last axis varying fastest), their
// labels joined with " · ".
struct SheetTile {
  std::vector<std::size_t> values;  // the value of each axis
  int x = 0, y = 0;                 // the tile's top-left pixel in the sheet
  std::string label;                // the values' labels joined
};

struct ContactSheet {
  Image image;  // linear, like a render; labels in white on a dark margin
  int tile_width = 0, tile_height = 0;
  int rows = 0, columns = 0;
  int column_labels_y = 0;       // the top of the band of column labels (the tiles start under it)
  std::vector<SheetTile> tiles;  // row by row
};

// The scene and settings of the tile with `values` (index per axis), applied in the axes' order.
void apply_axis_values(const std::vector<CompareAxis>& axes, const std::vector<std::size_t>& values, Scene& scene,
                       RenderSettings& settings);

// Called before each tile is rendered (done tiles so far, the total, the tile's label).
using TileProgress = std::function<void(int done, int total, const std::string& label)>;

// Renders every tile with `settings` (its width and height are the tile's) edited by the axes, once
// prepared (one Renderer for the whole sheet), and lays them out with row and column labels.
ContactSheet make_contact_sheet(const Scene& scene, const RenderSettings& settings, const std::vector<CompareAxis>& axes,
                                const TileProgress& progress = {});

// The tile's pixels cut out of the sheet.
Image tile_image(const ContactSheet& sheet, const SheetTile& tile);

}  // namespace shadelab
