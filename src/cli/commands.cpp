#include "cli/commands.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/tools/sheet.hpp"

namespace shadelab::cli {
namespace {

template <class Enum>
Enum parse_or_throw(const std::string& flag, const std::string& value, std::optional<Enum> (*parse)(std::string_view),
                    const char* expected) {
  if (auto e = parse(value)) return *e;
  throw InputError({}, flag, fmt::format("'{}' is not a valid value; expected one of {}", value, expected));
}

std::string absolute(const std::string& path) {
  std::error_code ec;
  const auto p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

void check_output_path(const std::string& output) {
  if (output.empty()) throw InputError({}, "-o", "an output file is required (e.g. -o picture.png)");
  image_format_for(output);  // fail on an unknown extension before spending time on a render
}

}  // namespace

void apply_overrides(const SettingsOverrides& o, RenderSettings& s) {
  if (o.width) s.width = *o.width;
  if (o.height) s.height = *o.height;
  if (o.threads) s.threads = *o.threads;
  if (o.lighting)
    s.lighting = parse_or_throw("--lighting", *o.lighting, parse_lighting_model, "lambert, phong, blinn-phong, gl");
  if (o.shading) s.shading = parse_or_throw("--shading", *o.shading, parse_shading_model, "flat, gouraud, phong");
  if (o.backend) s.backend = parse_or_throw("--backend", *o.backend, parse_backend, "raster, ray, path");
  if (o.cull) s.cull = parse_or_throw("--cull", *o.cull, parse_cull_mode, "none, back");
  if (o.encoding) s.output = parse_or_throw("--encoding", *o.encoding, parse_output_encoding, "srgb, linear");
  if (o.ambient) s.ambient = *o.ambient;
  if (o.background) s.background = *o.background;
  if (o.local_viewer) s.local_viewer = *o.local_viewer;
  if (o.two_sided) s.two_sided = *o.two_sided;
  if (o.exposure) s.exposure = *o.exposure;
  if (o.shadows) s.shadows = *o.shadows;
  if (o.samples_per_pixel) s.samples_per_pixel = *o.samples_per_pixel;
  if (o.seed) s.seed = *o.seed;
  if (o.max_depth) s.max_depth = *o.max_depth;
}

void apply_view(const ViewOptions& view, Scene& scene) {
  const std::size_t triangles = scene.triangle_count();
  if (view.max_triangles && triangles > *view.max_triangles)
    throw InputError(scene.name, "", fmt::format("{} triangles is over the budget of --max-triangles {}", triangles,
                                                 *view.max_triangles));
  if (view.orthographic && !scene.camera.orthographic()) {
    // The orthographic view volume as tall as the perspective one where it meets the target.
    Camera& c = scene.camera;
    c.height = 2.0f * glm::length(c.target - c.eye) * std::tan(radians(c.fov_y) * 0.5f);
    c.projection_type = Projection::orthographic;
  }
}

int render_command(const RenderOptions& options) {
  check_output_path(options.output);
  const auto start = std::chrono::steady_clock::now();
  Scene scene = load_any(options.scene);
  apply_view(options.view, scene);
  RenderSettings settings = scene.settings;
  apply_overrides(options.settings, settings);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "shadelab: warning: %s\n", w.c_str());
  const Image image = render(scene, settings);
  write_image(options.output, image, EncodeSettings{settings.exposure, settings.output});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!options.quiet)
    std::printf("shadelab: wrote %s (%dx%d, %s lighting, %s shading, %s, %zu triangles, %.2f s)\n",
                absolute(options.output).c_str(), settings.width, settings.height,
                std::string(to_string(settings.lighting)).c_str(), std::string(to_string(settings.shading)).c_str(),
                std::string(to_string(settings.backend)).c_str(), scene.triangle_count(), seconds);
  return 0;
}

int sheet_command(const SheetOptions& options) {
  check_output_path(options.output);
  Scene scene = load_any(options.scene);
  RenderSettings settings = scene.settings;
  apply_overrides(options.settings, settings);
  settings.width = options.cell_width;
  settings.height = options.cell_height;
  SheetLayout layout;
  for (const std::string& l : options.lighting)
    layout.lighting.push_back(parse_or_throw("--lighting", l, parse_lighting_model, "lambert, phong, blinn-phong, gl"));
  for (const std::string& s : options.shading)
    layout.shading.push_back(parse_or_throw("--shading", s, parse_shading_model, "flat, gouraud, phong"));
  const Image sheet = make_comparison_sheet(scene, settings, layout);
  write_image(options.output, sheet, EncodeSettings{settings.exposure, settings.output});
  std::printf("shadelab: wrote %s (%zu x %zu renders of %s)\n", absolute(options.output).c_str(),
              layout.lighting.size(), layout.shading.size(), options.scene.c_str());
  return 0;
}

int scenes_command() {
  for (const std::string& name : builtin_scene_names())
    std::printf("%-10s %s\n", name.c_str(), builtin_scene_description(name).c_str());
  return 0;
}

}  // namespace shadelab::cli
