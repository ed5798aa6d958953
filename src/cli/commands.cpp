#include "cli/commands.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>

#include <unistd.h>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/ray/embree_accel.hpp"
#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/shading/surface.hpp"
#include "shadelab/core/parallel.hpp"
#include "shadelab/tools/bench.hpp"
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

// Coverage needs a format with an alpha channel.
void check_output_alpha(const RenderSettings& settings, const std::string& output) {
  const ImageFormat format = image_format_for(output);
  if (settings.transparent && (format == ImageFormat::ppm || format == ImageFormat::pfm))
    throw InputError(output, "--transparent", "needs an output format with alpha (.png or .exr); .ppm and .pfm have none");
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
  if (o.accelerator) {
    s.accelerator = parse_or_throw("--accel", *o.accelerator, parse_accelerator, "embree, bvh");
    if (s.accelerator == Accelerator::embree && !embree_available())
      throw InputError({}, "--accel", "embree is not built into this shadelab (install libembree-dev and rebuild); use --accel bvh");
  }
  if (o.ambient) s.ambient = *o.ambient;
  if (o.background) s.background = *o.background;
  if (o.local_viewer) s.local_viewer = *o.local_viewer;
  if (o.two_sided) s.two_sided = *o.two_sided;
  if (o.exposure) s.exposure = *o.exposure;
  if (o.shadows) s.shadows = *o.shadows;
  if (o.samples_per_pixel) s.samples_per_pixel = *o.samples_per_pixel;
  if (o.seed) s.seed = *o.seed;
  if (o.max_depth) s.max_depth = *o.max_depth;
  if (o.samples) {
    if (supersampling_grid(*o.samples) == 0)
      throw InputError({}, "--samples",
                       fmt::format("{} is not a perfect square; expected 1, 4, 9, 16, ... up to {} (a √N × √N grid per pixel)",
                                   *o.samples, kMaxSamples));
    s.samples = *o.samples;
  }
  if (o.transparent) s.transparent = *o.transparent;
}

std::optional<ViewDirection> view_direction(const ViewOptions& view) {
  if (view.view) {
    if (view.azimuth || view.elevation)
      throw InputError({}, "--view", "give either --view or --azimuth/--elevation, not both");
    if (auto named = named_view(*view.view)) return named;
    throw InputError({}, "--view", fmt::format("'{}' is not a view; expected one of {}", *view.view, named_view_list()));
  }
  if (!view.azimuth && !view.elevation) return std::nullopt;
  return ViewDirection{view.azimuth.value_or(kThreeQuarterView.azimuth), view.elevation.value_or(kThreeQuarterView.elevation)};
}

Scene load_viewed_scene(const std::string& name, const ViewOptions& view, const SettingsOverrides& overrides) {
  const std::optional<ViewDirection> direction = view_direction(view);
  const bool model = !is_builtin_scene(name) && is_model_file(name);
  if (view.camera_from_file) {
    if (direction)
      throw InputError({}, "--camera-from-file", "cannot be combined with --view, --azimuth or --elevation: the file's camera sets the view");
    if (view.orthographic)
      throw InputError({}, "--camera-from-file", "cannot be combined with --ortho: the file's camera sets the projection");
    if (!model) throw InputError(name, "--camera-from-file", "needs a model file with a camera (.gltf, .glb)");
  }
  // Framing fits the picture that will be rendered, so it needs the final width and height.
  auto aspect_of = [&](const RenderSettings& s) {
    return static_cast<double>(overrides.width.value_or(s.width)) / static_cast<double>(overrides.height.value_or(s.height));
  };
  Scene scene;
  if (model) {
    ModelFraming framing;
    framing.direction = direction.value_or(kThreeQuarterView);
    framing.projection = view.orthographic ? Projection::orthographic : Projection::perspective;
    framing.aspect = aspect_of(RenderSettings{});
    framing.camera_from_file = view.camera_from_file;
    scene = scene_from_model(name, framing);
  } else {
    scene = load_any(name);
    if (direction) {
      if (view.orthographic) scene.camera.projection_type = Projection::orthographic;
      frame_camera(scene, *direction, aspect_of(scene.settings));
    }
  }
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
  return scene;
}

namespace {

std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted.store(true); }

// The path tracer writes its picture as it goes (each write atomic), so a long render stopped by
// Ctrl-C, or killed, still leaves a valid image; Ctrl-C also stops it cleanly at the next progress call.
PathStats render_path_progressively(const Scene& scene, const RenderSettings& settings, const std::string& output,
                                    bool quiet, std::optional<double> max_seconds, bool& over_time) {
  validate_settings(settings);
  const EncodeSettings encode{settings.exposure, settings.output};
  const bool live = !quiet && isatty(STDERR_FILENO);
  interrupted.store(false);
  auto previous = std::signal(SIGINT, on_interrupt);
  const auto start = std::chrono::steady_clock::now();
  const PathProgress progress = [&](const Image& average, int samples_done) {
    write_image(output, average, encode);
    if (live) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "\rshadelab: path tracing %d/%d samples per pixel, %.2f M samples/s   ", samples_done,
                   settings.samples_per_pixel,
                   static_cast<double>(samples_done) * settings.width * settings.height / std::max(s, 1e-9) / 1e6);
    }
    if (max_seconds && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= *max_seconds) {
      over_time = true;
      return false;
    }
    return !interrupted.load();
  };
  PathProgressOptions every;
  if (max_seconds) every.every_seconds = std::clamp(*max_seconds / 8.0, 0.05, every.every_seconds);
  PathResult result;
  try {
    result = render_path(scene, settings, progress, every);
  } catch (...) {
    std::signal(SIGINT, previous);
    throw;
  }
  std::signal(SIGINT, previous);
  if (live) std::fprintf(stderr, "\n");
  write_image(output, result.image, encode);
  return result.stats;
}

}  // namespace

int render_command(const RenderOptions& options) {
  check_output_path(options.output);
  const auto start = std::chrono::steady_clock::now();
  Scene scene = load_viewed_scene(options.scene, options.view, options.settings);
  RenderSettings settings = scene.settings;
  apply_overrides(options.settings, settings);
  check_output_alpha(settings, options.output);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "shadelab: warning: %s\n", w.c_str());
  for (const std::string& w : texture_warnings(scene, settings)) std::fprintf(stderr, "shadelab: warning: %s\n", w.c_str());
  std::string extra;
  bool stopped = false, over_time = false;
  if (settings.backend == Backend::path) {
    const PathStats stats =
        render_path_progressively(scene, settings, options.output, options.quiet, options.max_seconds, over_time);
    extra = fmt::format(", {} samples per pixel{}, {:.2f} M samples/s", stats.samples_per_pixel,
                        over_time ? " (the --max-seconds budget)" : "", stats.samples_per_second / 1e6);
    stopped = stats.stopped && !over_time;
  } else {
    write_image(options.output, render(scene, settings), EncodeSettings{settings.exposure, settings.output});
    if (settings.samples > 1) extra = fmt::format(", {} samples per pixel", settings.samples);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!options.quiet || stopped)
    std::printf("shadelab: %s %s (%dx%d, %s lighting, %s shading, %s, %zu triangles%s, %.2f s)\n",
                stopped ? "stopped early; wrote" : "wrote", absolute(options.output).c_str(), settings.width,
                settings.height, std::string(to_string(settings.lighting)).c_str(),
                std::string(to_string(settings.shading)).c_str(), std::string(to_string(settings.backend)).c_str(),
                scene.triangle_count(), extra.c_str(), seconds);
  return stopped ? 130 : 0;  // 130: stopped by Ctrl-C, as shells report it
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

int bench_command(const BenchOptions& options) {
  std::printf("%-58s %10s %10s %10s %10s\n", "frame", "triangles", "median ms", "min ms", "max ms");
  for (BenchCase& c : standard_bench_cases(options.quick)) {
    c.settings.threads = options.threads;
    const BenchResult r = run_bench_case(c, options.repetitions);
    std::printf("%-58s %10zu %10.1f %10.1f %10.1f\n", r.name.c_str(), r.triangles, r.median_ms, r.min_ms, r.max_ms);
    std::fflush(stdout);
  }
  std::printf("(%d repetitions after a warm-up frame, %d threads)\n", options.repetitions,
              resolve_threads(options.threads));
  return 0;
}

int scenes_command() {
  for (const std::string& name : builtin_scene_names())
    std::printf("%-10s %s\n", name.c_str(), builtin_scene_description(name).c_str());
  return 0;
}

namespace {

std::string vec3_text(Vec3 v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z); }

}  // namespace

int info_command(const std::string& path) {
  const ModelData model = load_model(path);
  const ModelStats s = model_stats(model);
  std::string out = fmt::format("{}\n", path);
  out += fmt::format("meshes:    {}\ntriangles: {}\nvertices:  {}\nmaterials: {}\ntextures:  {}\nlights:    {}\ncameras:   {}\n",
                     s.meshes, s.triangles, s.vertices, s.materials, s.textures, s.lights, s.cameras);
  out += fmt::format("bounds:    min {} max {} size {}\n", vec3_text(s.bounds.min), vec3_text(s.bounds.max),
                     vec3_text(s.bounds.extent()));
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    const Mesh& m = model.meshes[i];
    out += fmt::format("mesh {}: \"{}\", {} triangles, {} vertices, material \"{}\"{}{}\n", i, model.mesh_names[i],
                       m.triangle_count(), m.vertex_count(), model.materials[model.mesh_materials[i]].name,
                       m.uvs.empty() ? "" : ", uvs", m.colors.empty() ? "" : ", vertex colours");
  }
  for (const std::string& t : model.textures) out += fmt::format("texture: {}\n", t);
  for (const ModelCamera& c : model.cameras)
    out += fmt::format("camera: \"{}\" ({}) at {} looking at {}\n", c.name, c.camera.orthographic() ? "orthographic" : "perspective",
                       vec3_text(c.camera.eye), vec3_text(c.camera.target));
  out += fmt::format("warnings:  {}\n", model.warnings.size());
  for (const std::string& w : model.warnings) out += fmt::format("warning: {}\n", w);
  std::fputs(out.c_str(), stdout);
  return 0;
}

}  // namespace shadelab::cli
