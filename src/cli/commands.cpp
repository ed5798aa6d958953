#include "cli/commands.hpp"
#include "cli/lecture_scenes.hpp"
#include "cli/radiosity_command.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/progress.hpp"
#include "shadelab/core/error.hpp"
#include "shadelab/core/input.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/ray/embree_accel.hpp"
#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/shading/lighting.hpp"
#include "shadelab/shading/surface.hpp"
#include "shadelab/core/parallel.hpp"
#include "shadelab/tools/bench.hpp"

namespace shadelab::cli {
namespace {

template <class Enum>
Enum parse_or_throw(const std::string& flag, const std::string& value, std::optional<Enum> (*parse)(std::string_view),
                    std::string_view expected) {
  if (auto e = parse(value)) return *e;
  throw InputError({}, flag, fmt::format("'{}' is not a valid value; expected one of {}", value, expected));
}

std::string absolute(const std::string& path) {
  std::error_code ec;
  const auto p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

// Coverage needs a format with an alpha channel.
void check_output_alpha(const RenderSettings& settings, const std::string& output) {
  const ImageFormat format = image_format_for(output);
  if (settings.transparent && (format == ImageFormat::ppm || format == ImageFormat::pfm))
    throw InputError(output, "--transparent", "needs an output format with alpha (.png or .exr); .ppm and .pfm have none");
}

}  // namespace

void check_output_path(const std::string& output) {
  if (output.empty()) throw InputError({}, "-o", "an output file is required (e.g. -o picture.png)");
  image_format_for(output);  // fail on an unknown extension before spending time on a render
  require_replaceable_file(output);  // never a device, a FIFO or a directory
}

// The output must not be one of the run's inputs (the scene file, a model file, a texture), however it
// is named (links, "./"): writing it would destroy what the picture was made from.
void check_output_is_not_an_input(const std::string& output, const Scene& scene) {
  std::vector<std::string> inputs = scene.sources;
  for (const Material& m : scene.materials)
    for (const SurfaceMaterial* side : {&m.front, &m.back})
      for (const std::string* map : {&side->diffuse_map, &side->bump_map, &side->normal_map})
        if (!map->empty()) inputs.push_back(*map);
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (std::filesystem::equivalent(output, input, ec))
      throw InputError(output, "-o", "is one of this render's inputs (" + input + "); refusing to overwrite it");
  }
}


void apply_overrides(const SettingsOverrides& o, RenderSettings& s) {
  if (o.width) s.width = *o.width;
  if (o.height) s.height = *o.height;
  if (o.threads) {
    s.threads = *o.threads;
    if (s.threads > kMaxThreadsPerCore * hardware_threads())
      std::fprintf(stderr, "shadelab: warning: --threads %d is more than %d per core; using %d\n", s.threads,
                   kMaxThreadsPerCore, resolve_threads(s.threads));
  }
  if (o.lighting)
    s.lighting = parse_or_throw("--lighting", *o.lighting, parse_lighting_model,
                                fmt::format("{}", fmt::join(lighting_model_names(), ", ")));
  if (o.shading) s.shading = parse_or_throw("--shading", *o.shading, parse_shading_model, "flat, gouraud, phong");
  if (o.backend) s.backend = parse_or_throw("--backend", *o.backend, parse_backend, "raster, ray, path, radiosity");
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
  if (o.patch_size) s.patch_size = *o.patch_size;
  if (o.radiosity_threshold) s.radiosity_threshold = *o.radiosity_threshold;
  if (o.seed) s.seed = *o.seed;
  if (o.max_depth) s.max_depth = *o.max_depth;
  if (o.path_brdf) s.path_brdf = parse_or_throw("--path-brdf", *o.path_brdf, parse_path_brdf, "lecture, physical");
  if (o.samples) {
    if (supersampling_grid(*o.samples) == 0)
      throw InputError({}, "--samples",
                       fmt::format("{} is not a perfect square; expected 1, 4, 9, 16, ... up to {} (a √N × √N grid per pixel)",
                                   *o.samples, kMaxSamples));
    s.samples = *o.samples;
  }
  if (o.transparent) s.transparent = *o.transparent;
  apply_npr_overrides(o.npr, s);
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

namespace {

// --up's value ("y" or "z", checked by the parser) as an axis.
std::optional<UpAxis> up_axis(const std::optional<std::string>& up) {
  if (!up) return std::nullopt;
  if (auto axis = up_axis_named(*up)) return axis;
  throw InputError({}, "--up", fmt::format("'{}' is not an axis; expected y or z", *up));
}

}  // namespace

Scene load_viewed_scene(const std::string& requested, const ViewOptions& view, const SettingsOverrides& overrides) {
  const std::string name = resolve_scene_name(requested);  // a library name such as lecture/inverse-square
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
    framing.up = up_axis(view.up);
    scene = scene_from_model(name, framing);
  } else {
    if (view.up)
      throw InputError(name, "--up", "applies to a model file; in a scene file, give \"up\" on each mesh object");
    scene = load_any(name);
    if (direction) {
      if (view.orthographic) scene.camera.projection_type = Projection::orthographic;
      frame_camera(scene, *direction, aspect_of(scene.settings));
    }
  }
  const std::size_t triangles = scene.triangle_count();
  // The loaders counted before loading; a built-in scene (or a budget set after loading) is held here.
  if (triangles > input_limits().triangles)
    throw InputError(scene.name, "", fmt::format("{} triangles is over the budget of --max-triangles {}", triangles,
                                                 input_limits().triangles));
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
  const EncodeSettings encode = encode_settings(settings);
  Progress bar(Progress::mode_for(quiet));
  bar.begin("path tracing", settings.samples_per_pixel, "samples per pixel");
  interrupted.store(false);
  auto previous = std::signal(SIGINT, on_interrupt);
  const auto start = std::chrono::steady_clock::now();
  const PathProgress progress = [&](const Image& average, int samples_done) {
    write_image(output, average, encode);
    bar.update(samples_done);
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
  bar.update(result.stats.samples_per_pixel);
  bar.end();
  write_image(output, result.image, encode);
  return result.stats;
}

// The path tracer's own BRDF, as the status line names it.
std::string path_brdf_name(const RenderSettings& s) {
  if (s.path_brdf == PathBrdf::lecture) return fmt::format("lecture BRDF ({} lighting)", to_string(s.lighting));
  return "physical BRDF (Lambert + normalised Phong)";
}

// What the path tracer does not take from the flags given: the physical BRDF has no lighting model, and
// every BRDF is evaluated per hit, so Gouraud and flat shading are not what the local back ends draw.
std::vector<std::string> path_ignored_flags(const SettingsOverrides& given, const RenderSettings& s) {
  std::vector<std::string> warnings;
  if (given.lighting && s.path_brdf == PathBrdf::physical)
    warnings.push_back(fmt::format("the path tracer ignores --lighting {}: its physical BRDF is Lambert + normalised "
                                   "Phong (--path-brdf lecture uses the lighting model)",
                                   to_string(s.lighting)));
  if (given.shading && s.shading == ShadingModel::gouraud)
    warnings.push_back("the path tracer ignores --shading gouraud: it shades every hit with the interpolated normal, as phong");
  if (given.shading && s.shading == ShadingModel::flat)
    warnings.push_back("the path tracer reads --shading flat as the facet's normal at every hit, not one colour per triangle");
  return warnings;
}

}  // namespace

int render_command(const RenderOptions& options) {
  check_output_path(options.output);
  const auto start = std::chrono::steady_clock::now();
  Scene scene = load_viewed_scene(options.scene, options.view, options.settings);
  validate_scene(scene);
  check_output_is_not_an_input(options.output, scene);
  RenderSettings settings = scene.settings;
  apply_overrides(options.settings, settings);
  check_output_alpha(settings, options.output);
  std::vector<std::string> warnings = scene.warnings;
  for (std::string& w : texture_warnings(scene, settings)) warnings.push_back(std::move(w));
  for (std::string& w : lighting_warnings(scene, settings)) warnings.push_back(std::move(w));
  if (settings.backend == Backend::path)
    for (std::string& w : path_ignored_flags(options.settings, settings)) warnings.push_back(std::move(w));
  if (!options.quiet)
    for (const std::string& w : warnings) std::fprintf(stderr, "shadelab: warning: %s\n", printable(w, 300).c_str());
  const OutputEncoding encoding = encoding_for(image_format_for(options.output), settings.output);
  const std::optional<TermsOverlayPlan> plan = plan_terms_overlay(options.terms, scene, settings, options.output);
  std::string extra;
  bool stopped = false, over_time = false;
  if (settings.backend == Backend::path) {
    const PathStats stats =
        render_path_progressively(scene, settings, options.output, options.quiet || options.json, options.max_seconds, over_time);
    extra = fmt::format(", {} samples per pixel{}, {:.2f} M samples/s", stats.samples_per_pixel,
                        over_time ? " (the --max-seconds budget)" : "", stats.samples_per_second / 1e6);
    stopped = stats.stopped && !over_time;
  } else if (settings.backend == Backend::radiosity) {
    extra = render_radiosity_progressively(scene, settings, options.output, options.quiet);
  } else {
    // A big picture takes seconds: say so (render() has no progress of its own to report).
    Progress progress(Progress::mode_for(options.quiet || options.json));
    const bool big = static_cast<long long>(settings.width) * settings.height * settings.samples >= (1LL << 22);
    if (big) progress.begin("rendering", 1, "frame");
    Image picture = render(scene, settings);
    progress.update(1);
    progress.end();
    if (plan) picture = write_terms_and_overlay(*plan, scene, settings, std::move(picture), options.quiet || options.json);
    write_image(options.output, picture, encode_settings(settings));
    if (settings.samples > 1) extra = fmt::format(", {} samples per pixel", settings.samples);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The local back ends name their lighting and shading models; the path tracer its BRDF.
  const std::string models = settings.backend == Backend::path
                                 ? path_brdf_name(settings)
                                 : fmt::format("{} lighting, {} shading", to_string(settings.lighting), to_string(settings.shading));
  if (options.json) {
    nlohmann::json report = {{"output", absolute(options.output)},
                             {"width", settings.width},
                             {"height", settings.height},
                             {"lighting", to_string(settings.lighting)},
                             {"shading", to_string(settings.shading)},
                             {"backend", to_string(settings.backend)},
                             {"models", models},
                             {"triangles", scene.triangle_count()},
                             {"encoding", to_string(encoding)},
                             {"exposure", settings.exposure},
                             {"samples", settings.backend == Backend::path ? settings.samples_per_pixel : settings.samples},
                             {"seconds", seconds},
                             {"stopped", stopped},
                             {"warnings", warnings}};
    std::printf("%s\n", report.dump().c_str());
  } else if (!options.quiet || stopped) {
    std::printf("shadelab: %s %s (%dx%d, %s, %s, %zu triangles%s, %s, %.2f s)\n", stopped ? "stopped early; wrote" : "wrote",
                absolute(options.output).c_str(), settings.width, settings.height, models.c_str(),
                std::string(to_string(settings.backend)).c_str(), scene.triangle_count(), extra.c_str(),
                encoding == OutputEncoding::linear ? "linear radiance" : "sRGB-encoded", seconds);
  }
  return stopped ? 130 : 0;  // 130: stopped by Ctrl-C, as shells report it
}

// sheet_command is in compare_command.cpp: a comparison along the lighting and shading axes.

namespace {

// The frame figures of one timed workload, as `bench --json` writes them.
nlohmann::json frame_json(const BenchResult& r) {
  return {{"frame_ms", {{"median", r.median_ms}, {"min", r.min_ms}, {"max", r.max_ms}}},
          {"frames", r.frames},
          {"prepare_ms", r.prepare_ms},
          {"triangles", r.triangles},
          {"width", r.width},
          {"height", r.height}};
}

// SCENE loaded once (load_ms), prepared once, its frames timed.
int bench_scene(const BenchOptions& options) {
  const auto load_start = std::chrono::steady_clock::now();
  Scene scene = load_viewed_scene(options.scene, ViewOptions{}, options.settings);
  const double load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - load_start).count();
  RenderSettings settings = scene.settings;
  apply_overrides(options.settings, settings);
  validate_settings(settings);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "shadelab: warning: %s\n", printable(w, 300).c_str());
  const int warmups = options.warmups.value_or(3);
  const BenchResult r = run_bench_case(BenchCase{options.scene, std::move(scene), settings}, options.frames.value_or(15), warmups);
  const double rss = peak_rss_mb();
  const int threads = resolve_threads(settings.threads);
  if (options.json) {
    nlohmann::json report = frame_json(r);
    report.update({{"scene", options.scene},
                   {"backend", to_string(settings.backend)},
                   {"lighting", to_string(settings.lighting)},
                   {"shading", to_string(settings.shading)},
                   {"shadows", settings.shadows},
                   {"threads", threads},
                   {"warmups", warmups},
                   {"load_ms", load_ms},
                   {"peak_rss_mb", rss}});
    std::printf("%s\n", report.dump().c_str());
    return 0;
  }
  std::printf("%s: %dx%d, %s lighting, %s shading, %s%s, %zu triangles, %d threads\n", options.scene.c_str(), r.width,
              r.height, std::string(to_string(settings.lighting)).c_str(), std::string(to_string(settings.shading)).c_str(),
              std::string(to_string(settings.backend)).c_str(), settings.shadows ? " + shadows" : "", r.triangles, threads);
  std::printf("frame %.2f ms median (min %.2f, max %.2f) over %d frames after %d warm-ups\n", r.median_ms, r.min_ms,
              r.max_ms, r.frames, warmups);
  std::printf("load %.1f ms, prepare %.1f ms, peak memory %.1f MiB\n", load_ms, r.prepare_ms, rss);
  return 0;
}

}  // namespace

int bench_command(const BenchOptions& options) {
  if (!options.scene.empty()) return bench_scene(options);
  const int frames = options.frames.value_or(5), warmups = options.warmups.value_or(1);
  std::vector<BenchCase> cases = standard_bench_cases(options.quick);
  for (BenchCase& c : cases) {
    apply_overrides(options.settings, c.settings);
    validate_settings(c.settings);
  }
  if (!options.json)
    std::printf("%-68s %9s %9s %10s %10s %8s %8s\n", "workload", "triangles", "size", "prepare ms", "median ms", "min ms",
                "max ms");
  nlohmann::json rows = nlohmann::json::array();
  for (BenchCase& c : cases) {
    const std::string size = fmt::format("{}x{}", c.settings.width, c.settings.height);
    const BenchResult r = run_bench_case(std::move(c), frames, warmups);
    if (options.json) {
      nlohmann::json row = frame_json(r);
      row["name"] = r.name;
      rows.push_back(std::move(row));
      continue;
    }
    std::printf("%-68s %9zu %9s %10.1f %10.1f %8.1f %8.1f\n", r.name.c_str(), r.triangles, size.c_str(), r.prepare_ms,
                r.median_ms, r.min_ms, r.max_ms);
    std::fflush(stdout);
  }
  if (options.json) {
    const nlohmann::json report = {{"cases", rows},        {"frames", frames},
                                   {"warmups", warmups},  {"cores", resolve_threads(0)},
                                   {"peak_rss_mb", peak_rss_mb()}};
    std::printf("%s\n", report.dump(2).c_str());
    return 0;
  }
  std::printf("(median of the frames timed: %d per workload after %d warm-up; each prepared once; all threads = %d; peak memory %.1f MiB)\n",
              frames, warmups, resolve_threads(0), peak_rss_mb());
  return 0;
}

int scenes_command() {
  for (const std::string& name : builtin_scene_names())
    std::printf("%-10s %s\n", name.c_str(), builtin_scene_description(name).c_str());
  print_library_scenes();
  return 0;
}

namespace {

std::string vec3_text(Vec3 v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z); }

}  // namespace

int info_command(const std::string& path, const std::optional<std::string>& up) {
  const std::optional<UpAxis> chosen = up_axis(up);
  const ModelData model = load_model(path);
  const ModelStats s = model_stats(model, chosen);
  const Mat4 turn = up_axis_turn(model_up_axis(model, chosen));
  std::string out = fmt::format("{}\n", path);
  out += fmt::format("meshes:    {}\ntriangles: {}\nvertices:  {}\nmaterials: {}\ntextures:  {}\nlights:    {}\ncameras:   {}\n",
                     s.meshes, s.triangles, s.vertices, s.materials, s.textures, s.lights, s.cameras);
  out += fmt::format("up:        the file's +{}, shown as +Y\n", model_up_axis(model, chosen) == UpAxis::z ? "Z" : "Y");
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
                       vec3_text(transform_point(turn, c.camera.eye)), vec3_text(transform_point(turn, c.camera.target)));
  out += fmt::format("warnings:  {}\n", model.warnings.size());
  for (const std::string& w : model.warnings) out += fmt::format("warning: {}\n", printable(w, 300));
  std::fputs(out.c_str(), stdout);
  return 0;
}

}  // namespace shadelab::cli
