// cli/compare_command.cpp — `shadelab compare` (and `sheet`, its older form): a labelled contact sheet.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "cli/progress.hpp"
#include "cli/commands.hpp"
#include "cli/tool_commands.hpp"
#include "shadelab/image/compare.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/shading/lighting.hpp"
#include "shadelab/tools/compare.hpp"
#include "shadelab/tools/text.hpp"

namespace shadelab::cli {
namespace {

template <class Enum>
std::vector<Enum> parse_all(const char* flag, const std::vector<std::string>& names,
                            std::optional<Enum> (*parse)(std::string_view), std::string_view expected) {
  std::vector<Enum> out;
  for (const std::string& n : names) {
    if (auto e = parse(n)) {
      out.push_back(*e);
      continue;
    }
    throw InputError({}, flag, fmt::format("'{}' is not a valid value; expected one of {}", n, expected));
  }
  return out;
}

// The raster tiles against the path-traced tiles of the same settings: what the local models' constant
// ambient term (and their other simplifications) cost against global illumination.
void print_ambient_error(const ContactSheet& sheet, const std::vector<CompareAxis>& axes) {
  const auto backend = std::find_if(axes.begin(), axes.end(), [](const CompareAxis& a) { return a.name == "backend"; });
  if (backend == axes.end()) return;
  const std::size_t b = static_cast<std::size_t>(backend - axes.begin());
  auto index_of = [&](const char* label) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < backend->values.size(); ++i)
      if (backend->values[i].label == label) return i;
    return std::nullopt;
  };
  const auto raster = index_of("raster"), path = index_of("path");
  if (!raster || !path) return;
  for (const SheetTile& t : sheet.tiles) {
    if (t.values[b] != *raster) continue;
    for (const SheetTile& u : sheet.tiles) {
      std::vector<std::size_t> expected = t.values;
      expected[b] = *path;
      if (u.values != expected) continue;
      const ImageDifference d = compare_images(tile_image(sheet, t), tile_image(sheet, u), 0.0f);
      std::string others;
      for (std::size_t a = 0; a < axes.size(); ++a)
        if (a != b) others += (others.empty() ? "" : " \u00B7 ") + axes[a].values[t.values[a]].label;
      std::printf("shadelab: ambient approximation: raster vs path RMSE %.4f (linear radiance%s%s)\n", d.rmse,
                  others.empty() ? "" : ", ", others.c_str());
    }
  }
}

}  // namespace

int compare_command(const CompareOptions& options) {
  check_output_path(options.output);
  SettingsOverrides overrides = options.settings;
  overrides.width = overrides.width.value_or(320);
  overrides.height = overrides.height.value_or(240);
  Scene scene = load_viewed_scene(options.scene, ViewOptions{}, overrides);
  validate_scene(scene);
  check_output_is_not_an_input(options.output, scene);
  RenderSettings settings = scene.settings;
  apply_overrides(overrides, settings);
  validate_settings(settings);

  std::vector<std::string> order = options.axis_order;
  if (order.empty()) {
    for (const char* name : {"lighting", "shading", "backend"}) order.push_back(name);
    order.insert(order.end(), options.vary.size(), "vary");
  }
  std::vector<CompareAxis> axes;
  std::size_t next_vary = 0;
  for (const std::string& name : order) {
    if (name == "lighting" && !options.lighting.empty())
      axes.push_back(lighting_axis(parse_all("--lighting", options.lighting, parse_lighting_model,
                                             fmt::format("{}", fmt::join(lighting_model_names(), ", ")))));
    if (name == "shading" && !options.shading.empty())
      axes.push_back(shading_axis(parse_all("--shading", options.shading, parse_shading_model, "flat, gouraud, phong")));
    if (name == "backend" && !options.backend.empty())
      axes.push_back(backend_axis(parse_all("--backend", options.backend, parse_backend, "raster, ray, path")));
    if (name == "vary" && next_vary < options.vary.size()) axes.push_back(parse_vary(options.vary[next_vary++], scene));
  }
  if (axes.empty())
    throw InputError({}, "--lighting/--shading/--backend/--vary", "give at least one axis to compare along, e.g. --lighting phong,blinn-phong");

  if (!options.quiet) {
    std::vector<std::string> warnings = scene.warnings;
    const auto lighting_axis_given = std::find_if(axes.begin(), axes.end(), [](const CompareAxis& a) { return a.name == "lighting"; });
    const std::vector<LightingModel> models =
        lighting_axis_given == axes.end() ? std::vector<LightingModel>{settings.lighting}
                                          : parse_all("--lighting", options.lighting, parse_lighting_model, "");
    for (LightingModel lighting : models) {
      RenderSettings row = settings;
      row.lighting = lighting;
      for (std::string& w : lighting_warnings(scene, row))
        if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(std::move(w));
    }
    for (const std::string& w : warnings) std::fprintf(stderr, "shadelab: warning: %s\n", w.c_str());
    if (!real_font_available())
      std::fprintf(stderr, "shadelab: warning: font %s not found (install fonts-dejavu-core); labels use the bitmap font\n",
                   font_path().c_str());
  }

  Progress progress(Progress::mode_for(options.quiet));
  auto tile_started = std::chrono::steady_clock::now();
  std::string previous;
  const TileProgress on_tile = [&](int done, int total, const std::string& label) {
    if (done == 0) progress.begin("rendering tiles", total, "tiles");
    if (done > 0)
      progress.note(fmt::format("tile {}/{} ({}) in {:.2f} s", done, total, previous,
                                std::chrono::duration<double>(std::chrono::steady_clock::now() - tile_started).count()));
    progress.update(done);
    previous = label;
    tile_started = std::chrono::steady_clock::now();
  };
  const ContactSheet sheet = make_contact_sheet(scene, settings, axes, on_tile);
  progress.end();
  write_image(options.output, sheet.image, encode_settings(settings));
  if (!options.quiet) {
    print_ambient_error(sheet, axes);
    std::printf("shadelab: wrote %s (%d x %d tiles of %dx%d, %s)\n", options.output.c_str(), sheet.rows, sheet.columns,
                settings.width, settings.height, options.scene.c_str());
  }
  return 0;
}

// `sheet`: lighting models as rows, shading models as columns — compare with those two axes.
int sheet_command(const SheetOptions& options) {
  CompareOptions compare;
  compare.scene = options.scene;
  compare.output = options.output;
  compare.settings = options.settings;
  compare.settings.width = options.cell_width;
  compare.settings.height = options.cell_height;
  compare.lighting = options.lighting;
  compare.shading = options.shading;
  return compare_command(compare);
}

}  // namespace shadelab::cli
