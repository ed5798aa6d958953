// cli/main.cpp — the `shadelab` command: argument parsing only; the work is in commands.cpp.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "cli/commands.hpp"
#include "shadelab/scene/settings.hpp"

namespace {

using shadelab::cli::SettingsOverrides;

// Binds an optional<T>: the value is set only when the flag is given.
template <class T>
CLI::Option* optional_option(CLI::App& app, const std::string& name, std::optional<T>& target, const std::string& help) {
  return app.add_option_function<T>(name, [&target](const T& v) { target = v; }, help);
}

// Rejects NaN and infinity, which CLI11's Range lets through (every comparison with NaN is false).
const CLI::Validator kFinite(
    [](std::string& text) {
      try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v)) return std::string();
      } catch (const std::exception&) {
      }
      return "'" + text + "' is not a finite number";
    },
    "NUMBER");

CLI::Option* optional_vec3(CLI::App& app, const std::string& name, std::optional<shadelab::Vec3>& target,
                           const std::string& help) {
  return app
      .add_option_function<std::vector<float>>(
          name, [&target](const std::vector<float>& v) { target = shadelab::Vec3(v[0], v[1], v[2]); }, help)
      ->expected(3)
      ->check(kFinite)
      ->type_name("R G B");
}

bool known_command(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->get_name() == name) return true;
  return false;
}

void add_settings_flags(CLI::App& app, SettingsOverrides& s) {
  using shadelab::kMaxImageSide;
  optional_option(app, "--width", s.width, "image width in pixels")->check(CLI::Range(1, kMaxImageSide));
  optional_option(app, "--height", s.height, "image height in pixels")->check(CLI::Range(1, kMaxImageSide));
  optional_option(app, "--lighting", s.lighting, "lighting model: lambert, phong, blinn-phong, gl, none (unlit)")
      ->check(CLI::IsMember({"lambert", "phong", "blinn-phong", "gl", "none"}));
  optional_option(app, "--shading", s.shading, "shading model: flat, gouraud, phong")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
  optional_option(app, "--backend", s.backend, "renderer: raster, ray (ray caster) or path (path-traced reference)")
      ->check(CLI::IsMember({"raster", "ray", "path"}));
  optional_option(app, "--cull", s.cull, "face culling: none, back")->check(CLI::IsMember({"none", "back"}));
  optional_option(app, "--encoding", s.encoding,
                  "output encoding: srgb (for display) or linear; default: srgb for .png/.ppm, linear radiance for .pfm/.exr")
      ->check(CLI::IsMember({"srgb", "linear"}));
  optional_vec3(app, "--ambient", s.ambient, "global ambient light (GL_LIGHT_MODEL_AMBIENT)");
  optional_vec3(app, "--background", s.background, "background colour (linear)");
  app.add_flag_function("--local-viewer,!--no-local-viewer", [&s](std::int64_t n) { s.local_viewer = n > 0; },
                        "gl model: true view vector (GL_LIGHT_MODEL_LOCAL_VIEWER) or eye-space +Z");
  app.add_flag_function("--two-sided,!--one-sided", [&s](std::int64_t n) { s.two_sided = n > 0; },
                        "light back faces with the flipped normal and the back material");
  optional_option(app, "--exposure", s.exposure, "exposure in stops (values scaled by 2^EV)")
      ->check(kFinite & CLI::Range(-64.0f, 64.0f));
  optional_option(app, "--threads", s.threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
  optional_option(app, "--accel", s.accelerator,
                  "ray and path back ends: embree (the default where it is built in) or bvh (the project's own)")
      ->check(CLI::IsMember({"embree", "bvh"}));
  app.add_flag_function("--shadows,!--no-shadows", [&s](std::int64_t n) { s.shadows = n > 0; },
                        "cast shadows (shadow rays / shadow maps); off by default, as in OpenGL");
  optional_option(app, "--spp", s.samples_per_pixel, "path tracer: samples per pixel")->check(CLI::Range(1, 1 << 20));
  optional_option(app, "--seed", s.seed, "path tracer: random seed (the same seed gives the same image)");
  optional_option(app, "--max-depth", s.max_depth, "path tracer: path length (1 = direct light only)")
      ->check(CLI::Range(1, 1024));
  optional_option(app, "--path-brdf", s.path_brdf,
                  "path tracer: physical (Lambert + normalised Phong, the default) or lecture (the --lighting "
                  "model's own terms for the lights: --max-depth 1 is the ray caster's picture)")
      ->check(CLI::IsMember({"lecture", "physical"}));
  optional_option(app, "--samples", s.samples,
                  "anti-aliasing: samples per pixel on a regular grid, a perfect square (1, 4, 9, 16, ...); "
                  "raster and ray (the path tracer's --spp already anti-alias)")
      ->check(CLI::Range(1, shadelab::kMaxSamples));
  app.add_flag_function("--transparent,!--opaque", [&s](std::int64_t n) { s.transparent = n > 0; },
                        "alpha 0 where nothing was hit (PNG RGBA, EXR); not for .ppm or .pfm");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shadelab — lighting and shading, every formula visible.\n"
               "Renders scene files, model files and built-in scenes with the classic local-illumination models."};
  app.set_version_flag("--version", std::string("shadelab ") + SHADELAB_VERSION);
  app.require_subcommand(1);

  shadelab::cli::RenderOptions render;
  CLI::App* render_cmd = app.add_subcommand("render", "render a scene to an image file");
  render_cmd->add_option("scene", render.scene, "a .json scene file, a model (.obj .gltf .glb .stl .ply), or a built-in name (default: showcase)");
  render_cmd->add_option("-o,--out", render.output, "output image: .png, .ppm, .pfm or .exr")->required();
  render_cmd->add_flag("-q,--quiet", render.quiet, "print nothing on success");
  render_cmd->add_flag("--json", render.json, "print what was rendered as one JSON object (output, size, models, encoding, seconds, warnings)");
  render_cmd->add_flag("--ortho", render.view.orthographic, "orthographic camera with the same framing");
  optional_option(*render_cmd, "--max-triangles", render.view.max_triangles,
                  "refuse scenes with more triangles than this (a size budget)");
  optional_option(*render_cmd, "--max-seconds", render.max_seconds,
                  "path tracer: stop after this long with the samples done so far (a time budget)")
      ->check(kFinite & CLI::PositiveNumber);
  optional_option(*render_cmd, "--view", render.view.view,
                  "frame the model from front (+Z), back, left, right (+X), top (+Y), bottom or iso");
  optional_option(*render_cmd, "--up", render.view.up,
                  "a model file's up axis, y or z (default: z for STL, y for every other format)")
      ->check(CLI::IsMember({"y", "z"}));
  optional_option(*render_cmd, "--azimuth", render.view.azimuth,
                  "frame the model from this azimuth, degrees around +Y from +Z toward +X (default 35)")
      ->check(kFinite);
  optional_option(*render_cmd, "--elevation", render.view.elevation,
                  "frame the model from this elevation, degrees above the ground plane (default 25)")
      ->check(kFinite & CLI::Range(-90.0, 90.0));
  render_cmd->add_flag("--camera-from-file", render.view.camera_from_file,
                       "look through the model file's first camera (glTF) instead of framing it");
  add_settings_flags(*render_cmd, render.settings);

  shadelab::cli::SheetOptions sheet;
  CLI::App* sheet_cmd = app.add_subcommand("sheet", "render a labelled grid: lighting models x shading models");
  sheet_cmd->add_option("scene", sheet.scene, "a scene file, model or built-in name (default: showcase)");
  sheet_cmd->add_option("-o,--out", sheet.output, "output image")->required();
  sheet_cmd->add_option("--rows", sheet.lighting, "lighting models, one row each")
      ->check(CLI::IsMember({"lambert", "phong", "blinn-phong", "gl", "none"}));
  sheet_cmd->add_option("--columns", sheet.shading, "shading models, one column each")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
  sheet_cmd->add_option("--cell-width", sheet.cell_width, "width of one render")->check(CLI::Range(16, 4096));
  sheet_cmd->add_option("--cell-height", sheet.cell_height, "height of one render")->check(CLI::Range(16, 4096));
  add_settings_flags(*sheet_cmd, sheet.settings);

  app.add_subcommand("scenes", "list the built-in scenes");

  shadelab::cli::BenchOptions bench;
  CLI::App* bench_cmd = app.add_subcommand(
      "bench", "time frames of a scene prepared once (or, without SCENE, the named workloads as a table)");
  bench_cmd->add_option("scene", bench.scene, "a .json scene file, a model or a built-in name (default: the named workloads)");
  optional_option(*bench_cmd, "--frames,--repetitions", bench.frames, "frames timed (the median is reported)")
      ->check(CLI::Range(1, 100000));
  optional_option(*bench_cmd, "--warmups", bench.warmups, "untimed frames first")->check(CLI::Range(0, 1000));
  bench_cmd->add_flag("--quick", bench.quick, "the named workloads at 10k triangles only");
  bench_cmd->add_flag("--json", bench.json, "print one JSON object");
  add_settings_flags(*bench_cmd, bench.settings);

  shadelab::cli::ExplainOptions explain;
  CLI::App* explain_cmd = app.add_subcommand(
      "explain", "print every number behind one pixel: the hit, the normals, each light's terms, the 8-bit value "
      "(raster and ray back ends at --samples 1; the path tracer and anti-aliased pixels are refused)");
  explain_cmd->add_option("scene", explain.scene, "a scene file, model or built-in name (default: showcase)");
  explain_cmd->add_option("--pixel", explain.pixel, "the pixel X,Y (column, row from the top-left)")->required();
  explain_cmd->add_flag("--json", explain.json, "print one JSON object (docs/explain.md)");
  add_settings_flags(*explain_cmd, explain.settings);

  std::string info_file;
  CLI::App* info_cmd = app.add_subcommand("info", "print what a model file holds: meshes, triangles, materials, bounds, warnings");
  info_cmd->add_option("file", info_file, "a model file: .obj, .gltf, .glb, .stl or .ply")->required();
  std::optional<std::string> info_up;
  optional_option(*info_cmd, "--up", info_up, "the file's up axis, y or z, as for render (default: z for STL, y otherwise)")
      ->check(CLI::IsMember({"y", "z"}));

  // CLI11 would call a misspelt command a missing one; name it instead.
  if (argc > 1 && argv[1][0] != '-' && !known_command(app, argv[1])) {
    std::fprintf(stderr, "shadelab: unknown command '%s'; expected render, sheet, explain, scenes, info or bench (see shadelab --help)\n",
                 argv[1]);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One clear line and exit code 2 for every mistake on the command line.
    std::fprintf(stderr, "shadelab: %s (see shadelab --help)\n", e.what());
    return 2;
  }

  using namespace shadelab::cli;
  if (render_cmd->parsed()) return guarded("render", [&] { return render_command(render); });
  if (sheet_cmd->parsed()) return guarded("sheet", [&] { return sheet_command(sheet); });
  if (bench_cmd->parsed()) return guarded("bench", [&] { return bench_command(bench); });
  if (explain_cmd->parsed()) return guarded("explain", [&] { return explain_command(explain); });
  if (info_cmd->parsed()) return guarded("info", [&] { return info_command(info_file, info_up); });
  return guarded("scenes", [] { return scenes_command(); });
}
