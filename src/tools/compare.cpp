// tools/compare.cpp — owns contact sheets: axes of settings, `--vary` edits, the labelled grid.
#include "shadelab/tools/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/render/renderer.hpp"
#include "shadelab/tools/text.hpp"

namespace shadelab {

CompareAxis lighting_axis(const std::vector<LightingModel>& models) {
  CompareAxis axis{"lighting", {}};
  for (LightingModel m : models)
    axis.values.push_back({std::string(to_string(m)), [m](Scene&, RenderSettings& s) { s.lighting = m; }});
  return axis;
}

CompareAxis shading_axis(const std::vector<ShadingModel>& models) {
  CompareAxis axis{"shading", {}};
  for (ShadingModel m : models)
    axis.values.push_back({std::string(to_string(m)), [m](Scene&, RenderSettings& s) { s.shading = m; }});
  return axis;
}

CompareAxis backend_axis(const std::vector<Backend>& backends) {
  CompareAxis axis{"backend", {}};
  for (Backend b : backends)
    axis.values.push_back({std::string(to_string(b)), [b](Scene&, RenderSettings& s) { s.backend = b; }});
  return axis;
}

namespace {

[[noreturn]] void vary_error(const std::string& spec, const std::string& what) {
  throw InputError({}, "--vary", fmt::format("'{}': {}", spec, what));
}

double parse_number(const std::string& spec, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    vary_error(spec, fmt::format("'{}' is not a finite number", text));
  return v;
}

std::vector<std::string> split(const std::string& s, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == separator) {
      parts.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return parts;
}

// "material" → -1 (every one), "material[2]" → 2; the same for "light".
struct Target {
  std::string kind;
  long index = -1;
};

Target parse_target(const std::string& spec, const std::string& text) {
  const std::size_t bracket = text.find('[');
  Target t{text.substr(0, bracket)};
  if (t.kind != "material" && t.kind != "light")
    vary_error(spec, fmt::format("'{}' is not something to vary; expected material, material[i] or light[i]", t.kind));
  if (bracket == std::string::npos) {
    if (t.kind == "light") vary_error(spec, "name the light by its index: light[0], light[1], ...");
    return t;
  }
  if (text.back() != ']') vary_error(spec, "expected an index in brackets, e.g. material[0]");
  const std::string digits = text.substr(bracket + 1, text.size() - bracket - 2);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 6)
    vary_error(spec, fmt::format("'{}' is not an index", digits));
  t.index = std::stol(digits);
  return t;
}

std::string number_label(double v) { return fmt::format("{:g}", v); }
std::string vec3_label(Vec3 v) { return fmt::format("({:g}, {:g}, {:g})", v.x, v.y, v.z); }

using LightEdit = std::function<void(Light&)>;

// The edit of one light field to `v` (a number in v.x for the scalar fields), or none where the light's
// type has no such field.
std::optional<LightEdit> light_edit(const Light& light, const std::string& field, Vec3 v) {
  return std::visit(
      [&](const auto& source) -> std::optional<LightEdit> {
        using T = std::decay_t<decltype(source)>;
        if (field == "position") {
          if constexpr (std::is_same_v<T, PointLight> || std::is_same_v<T, SpotLight>)
            return [v](Light& l) { std::get<T>(l.source).position = v; };
          if constexpr (std::is_same_v<T, GlLight>)
            return [v](Light& l) {
              Vec4& p = std::get<GlLight>(l.source).position;
              p = Vec4(v, p.w == 0.0f ? 0.0f : 1.0f);
            };
        }
        if (field == "direction") {
          if constexpr (std::is_same_v<T, DirectionalLight> || std::is_same_v<T, SpotLight>)
            return [v](Light& l) { std::get<T>(l.source).direction = v; };
          if constexpr (std::is_same_v<T, GlLight>) return [v](Light& l) { std::get<GlLight>(l.source).spot_direction = v; };
        }
        if (field == "color") {
          if constexpr (!std::is_same_v<T, GlLight>) return [v](Light& l) { std::get<T>(l.source).color = v; };
        }
        if (field == "power") {
          if constexpr (std::is_same_v<T, PointLight> || std::is_same_v<T, SpotLight>)
            return [v](Light& l) { std::get<T>(l.source).power = v.x; };
        }
        if (field == "intensity") {
          if constexpr (std::is_same_v<T, DirectionalLight>) return [v](Light& l) { std::get<T>(l.source).intensity = v.x; };
        }
        return std::nullopt;
      },
      light.source);
}

const char* light_type(const Light& light) {
  constexpr const char* names[] = {"point", "directional", "spot", "gl"};
  return names[light.source.index()];
}

}  // namespace

CompareAxis parse_vary(const std::string& spec, const Scene& scene) {
  const std::size_t equals = spec.find('=');
  const std::size_t dot = spec.rfind('.', equals);
  if (equals == std::string::npos || dot == std::string::npos)
    vary_error(spec, "expected TARGET.FIELD=VALUES, e.g. material.shininess=5,20,80 or light[0].position=0,4,2;3,4,2");
  const Target target = parse_target(spec, spec.substr(0, dot));
  const std::string field = spec.substr(dot + 1, equals - dot - 1);
  const std::string values_text = spec.substr(equals + 1);
  const bool scalar = field == "shininess" || field == "power" || field == "intensity";
  const bool material_field = field == "shininess" || field == "ambient" || field == "diffuse" || field == "specular" ||
                              field == "emission";
  const bool light_field = field == "position" || field == "direction" || field == "color" || field == "power" ||
                           field == "intensity";
  if (target.kind == "material" && !material_field)
    vary_error(spec, fmt::format("a material has no '{}'; expected shininess, ambient, diffuse, specular or emission", field));
  if (target.kind == "light" && !light_field)
    vary_error(spec, fmt::format("a light has no '{}'; expected position, direction, color, power or intensity", field));
  const std::size_t count = target.kind == "material" ? scene.materials.size() : scene.lights.size();
  if (target.index >= static_cast<long>(count))
    vary_error(spec, fmt::format("{}[{}] does not exist: the scene has {} {}{}", target.kind, target.index, count,
                                 target.kind, count == 1 ? "" : "s"));
  if (target.kind == "material" && count == 0) vary_error(spec, "the scene has no materials");

  // The values: numbers, or triples.
  std::vector<Vec3> values;
  for (const std::string& item : split(values_text, scalar ? (values_text.find(';') != std::string::npos ? ';' : ',') : ';')) {
    if (scalar) {
      values.push_back(Vec3(static_cast<float>(parse_number(spec, item)), 0.0f, 0.0f));
      continue;
    }
    const std::vector<std::string> parts = split(item, ',');
    if (parts.size() != 3) vary_error(spec, fmt::format("'{}' is not three numbers X,Y,Z (separate the values with ';')", item));
    values.push_back(Vec3(static_cast<float>(parse_number(spec, parts[0])), static_cast<float>(parse_number(spec, parts[1])),
                          static_cast<float>(parse_number(spec, parts[2]))));
  }

  CompareAxis axis{spec.substr(0, equals), {}};
  axis.edits_materials = target.kind == "material";
  axis.edits_lights = target.kind == "light";
  for (Vec3 v : values) {
    const std::string label = field + " " + (scalar ? number_label(v.x) : vec3_label(v));
    if (target.kind == "material") {
      if (field == "shininess" && v.x < 0) vary_error(spec, "shininess must be 0 or more");
      const long index = target.index;
      axis.values.push_back({label, [field, v, index](Scene& s, RenderSettings&) {
                               auto set = [&](SurfaceMaterial& m) {
                                 if (field == "shininess") m.shininess = v.x;
                                 if (field == "ambient") m.ambient = v;
                                 if (field == "diffuse") m.diffuse = v;
                                 if (field == "specular") m.specular = v;
                                 if (field == "emission") m.emission = v;
                               };
                               for (std::size_t i = 0; i < s.materials.size(); ++i)
                                 if (index < 0 || static_cast<long>(i) == index) {
                                   set(s.materials[i].front);
                                   set(s.materials[i].back);
                                 }
                             }});
      continue;
    }
    const Light& light = scene.lights[static_cast<std::size_t>(target.index)];
    std::optional<LightEdit> edit = light_edit(light, field, v);
    if (!edit)
      vary_error(spec, fmt::format("light[{}] is a {} light, which has no '{}'", target.index, light_type(light), field));
    const auto index = static_cast<std::size_t>(target.index);
    axis.values.push_back({label, [edit = *edit, index](Scene& s, RenderSettings&) { edit(s.lights[index]); }});
  }
  return axis;
}

void apply_axis_values(const std::vector<CompareAxis>& axes, const std::vector<std::size_t>& values, Scene& scene,
                       RenderSettings& settings) {
  for (std::size_t a = 0; a < axes.size(); ++a) axes[a].values[values[a]].apply(scene, settings);
}

namespace {

constexpr int kPad = 6, kGap = 2;
const Vec3 kMargin{0.02f}, kInk{1.0f}, kDim{0.45f};

std::string joined_label(const std::vector<CompareAxis>& axes, const std::vector<std::size_t>& values, std::size_t from) {
  std::string label;
  for (std::size_t a = from; a < axes.size(); ++a) label += (a > from ? " \u00B7 " : "") + axes[a].values[values[a]].label;
  return label;
}

}  // namespace

ContactSheet make_contact_sheet(const Scene& scene, const RenderSettings& settings, const std::vector<CompareAxis>& axes,
                                const TileProgress& progress) {
  for (const CompareAxis& a : axes)
    if (a.values.empty()) throw InputError({}, a.name, "an axis of the comparison has no values");
  ContactSheet sheet;
  sheet.tile_width = settings.width;
  sheet.tile_height = settings.height;
  const bool row_axis = axes.size() >= 2;
  sheet.rows = row_axis ? static_cast<int>(axes[0].values.size()) : 1;
  const std::size_t first_column_axis = row_axis ? 1 : 0;
  sheet.columns = 1;
  for (std::size_t a = first_column_axis; a < axes.size(); ++a) sheet.columns *= static_cast<int>(axes[a].values.size());

  // Every tile's values, row by row, the last axis varying fastest.
  std::vector<std::vector<std::size_t>> grid;
  std::vector<std::size_t> values(axes.size(), 0);
  for (int t = 0; t < sheet.rows * sheet.columns; ++t) {
    grid.push_back(values);
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++values[a] < axes[a].values.size()) break;
      values[a] = 0;
    }
  }

  // Layout: a title line naming the axes, a band of column labels, a column of row labels on the left.
  const int size = std::clamp(settings.width / 16, 11, 16);
  const int line = text_height(size);
  int left = 0;
  if (row_axis)
    for (const AxisValue& v : axes[0].values) left = std::max(left, text_width(v.label, size) + 2 * kPad);
  left = std::min(left, std::max(settings.width, 60));
  std::string column_names;
  for (std::size_t a = first_column_axis; a < axes.size(); ++a) column_names += (a > first_column_axis ? " \u00D7 " : "") + axes[a].name;
  const std::string title = row_axis ? fmt::format("rows: {}   columns: {}", axes[0].name, column_names)
                                     : fmt::format("columns: {}", column_names);
  const int title_h = axes.empty() ? 0 : line + kPad, header_h = line + kPad;
  const int top = title_h + header_h;
  const int width = left + sheet.columns * settings.width + (sheet.columns - 1) * kGap;
  const int height = top + sheet.rows * settings.height + (sheet.rows - 1) * kGap;
  sheet.image = Image(std::max(width, 1), height, kMargin);
  sheet.column_labels_y = title_h;
  if (!axes.empty()) draw_text(sheet.image, kPad, kPad / 2, fit_text(title, size, width - 2 * kPad), size, kDim + 0.35f);

  Renderer renderer(scene);  // one preparation (BVH, textures, shadow maps) for every tile
  const bool materials = std::any_of(axes.begin(), axes.end(), [](const CompareAxis& a) { return a.edits_materials; });
  const bool lights = std::any_of(axes.begin(), axes.end(), [](const CompareAxis& a) { return a.edits_lights; });
  for (std::size_t t = 0; t < grid.size(); ++t) {
    const int row = static_cast<int>(t) / sheet.columns, column = static_cast<int>(t) % sheet.columns;
    SheetTile tile{grid[t], left + column * (settings.width + kGap), top + row * (settings.height + kGap),
                   joined_label(axes, grid[t], 0)};
    if (progress) progress(static_cast<int>(t), static_cast<int>(grid.size()), tile.label);
    Scene edited = scene;
    RenderSettings tile_settings = settings;
    apply_axis_values(axes, tile.values, edited, tile_settings);
    if (materials) renderer.set_materials(edited.materials);
    if (lights) renderer.set_lights(edited.lights);
    const Image image = renderer.render(tile_settings);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) sheet.image.at(tile.x + x, tile.y + y) = image.at(x, y);
    // Labels outside the tile: the column's above the first row, the row's left of the first column.
    if (row == 0) {
      const std::string label = fit_text(joined_label(axes, grid[t], first_column_axis), size, settings.width - 2 * kPad);
      draw_text(sheet.image, tile.x + (settings.width - text_width(label, size)) / 2, title_h + kPad / 2 - 1, label, size, kInk);
    }
    if (row_axis && column == 0) {
      const std::string label = fit_text(axes[0].values[grid[t][0]].label, size, left - 2 * kPad);
      draw_text(sheet.image, kPad, tile.y + (settings.height - line) / 2, label, size, kInk);
    }
    sheet.tiles.push_back(std::move(tile));
  }
  if (progress) progress(static_cast<int>(grid.size()), static_cast<int>(grid.size()), "");
  return sheet;
}

Image tile_image(const ContactSheet& sheet, const SheetTile& tile) {
  Image out(sheet.tile_width, sheet.tile_height);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) out.at(x, y) = sheet.image.at(tile.x + x, tile.y + y);
  return out;
}

}  // namespace shadelab
