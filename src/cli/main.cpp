// cli/main.cpp — the `shadelab` command: argument parsing only; the work is in commands.cpp.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>

#include "cli/bake_command.hpp"
#include "cli/commands.hpp"
#include "cli/npr_flags.hpp"
#include "cli/tool_commands.hpp"
#include "shadelab/core/error.hpp"
#include "shadelab/core/input.hpp"
#include "shadelab/image/io.hpp"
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
      ->check(kFinite & CLI::NonNegativeNumber)  // a colour, as a scene file's (one rule for both)
      ->type_name("R G B");
}

bool known_command(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->get_name() == name) return true;
  return false;
}

// `models` false leaves out --lighting, --shading and --backend (compare takes lists of them instead).
void add_settings_flags(CLI::App& app, SettingsOverrides& s, bool models = true) {
  using shadelab::kMaxImageSide;
  optional_option(app, "--width", s.width, "image width in pixels")->check(CLI::Range(1, kMaxImageSide));
  optional_option(app, "--height", s.height, "image height in pixels")->check(CLI::Range(1, kMaxImageSide));
  if (models) {
    optional_option(app, "--lighting", s.lighting,
                    "lighting model: lambert, phong, blinn-phong, gl, none (unlit), toon, gooch, baked (the vertex colours a bake stored)")
        ->check(CLI::IsMember(shadelab::lighting_model_names()));
    optional_option(app, "--shading", s.shading, "shading model: flat, gouraud, phong")
        ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
    optional_option(app, "--backend", s.backend,
                    "renderer: raster, ray (ray caster), path (path-traced reference) or radiosity (progressive refinement)")
        ->check(CLI::IsMember({"raster", "ray", "path", "radiosity"}));
  }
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
  optional_option(app, "--patch-size", s.patch_size,
                  "radiosity: the longest patch edge in scene units (default: a 16th of the scene's diagonal)")
      ->check(kFinite & CLI::PositiveNumber);
  optional_option(app, "--radiosity-threshold", s.radiosity_threshold,
                  "radiosity: stop when the unshot power is below this fraction of the power brought in (default 0.01)")
      ->check(kFinite & CLI::Range(1e-6, 1.0));
  app.add_flag_function("--transparent,!--opaque", [&s](std::int64_t n) { s.transparent = n > 0; },
                        "alpha 0 where nothing was hit (PNG RGBA, EXR); not for .ppm or .pfm");
  shadelab::cli::add_npr_flags(app, s.npr);
}

// The budgets every loader checks before it allocates (shadelab/core/input.hpp has the defaults).
void add_limit_flags(CLI::App& app, shadelab::InputLimits& limits) {
  const auto budget = [&app](const std::string& name, std::uint64_t& target, const std::string& help) {
    app.add_option(name, target, help + " (default " + std::to_string(target) + ")")
        ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62))
        ->group("Budgets");
  };
  budget("--max-triangles", limits.triangles, "refuse scenes with more triangles than this, counted before loading");
  budget("--max-vertices", limits.vertices, "refuse scenes with more vertices than this");
  budget("--max-instances", limits.instances, "refuse glTF node graphs that instance more nodes than this");
  budget("--max-texture-pixels", limits.texture_pixels, "refuse images (textures) larger than this many pixels");
  budget("--max-texture-bytes", limits.texture_bytes, "refuse scenes whose decoded textures take more bytes than this");
  budget("--max-file-bytes", limits.file_bytes, "refuse input files larger than this");
  budget("--max-polygon-corners", limits.polygon_corners, "refuse OBJ faces with more corners than this");
}

// SIGTERM and SIGINT end the process as they would, after removing any named temporary file a write
// had open (where the file system has no O_TMPFILE, see image/io.hpp).
extern "C" void on_terminating_signal(int signal_number) {
  shadelab::remove_temporary_files_from_signal_handler();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

int main(int argc, char** argv) {
  // Past `ulimit -f` a write fails with EFBIG (reported as one line) instead of the process being killed.
  std::signal(SIGXFSZ, SIG_IGN);
  std::signal(SIGTERM, on_terminating_signal);
  std::signal(SIGINT, on_terminating_signal);
  CLI::App app{"shadelab — lighting and shading, every formula visible.\n"
               "Renders scene files, model files and built-in scenes with the classic local-illumination models."};
  app.set_version_flag("--version", std::string("shadelab ") + SHADELAB_VERSION);
  app.require_subcommand(1);

  shadelab::InputLimits limits = shadelab::input_limits();
  shadelab::cli::RenderOptions render;
  CLI::App* render_cmd = app.add_subcommand("render", "render a scene to an image file");
  render_cmd->add_option("scene", render.scene, "a .json scene file, a model (.obj .gltf .glb .stl .ply), or a built-in name (default: showcase)");
  render_cmd->add_option("-o,--out", render.output, "output image: .png, .ppm, .pfm or .exr")->required();
  render_cmd->add_flag("-q,--quiet", render.quiet, "print nothing on success");
  render_cmd->add_flag("--json", render.json, "print what was rendered as one JSON object (output, size, models, encoding, seconds, warnings)");
  render_cmd->add_flag("--ortho", render.view.orthographic, "orthographic camera with the same framing");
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
  add_limit_flags(*render_cmd, limits);
  optional_option(*render_cmd, "--output-terms", render.terms.terms_dir,
                  "also write each term (ambient, diffuse, specular, emission, each light, normal, depth, uv) as DIR/NAME.pfm and .png");
  optional_option(*render_cmd, "--aov", render.terms.aov,
                  "write these terms beside -o (or into --output-terms DIR): ambient,diffuse,specular,emission,normal,depth,uv,lights=K,...");
  optional_option(*render_cmd, "--overlay", render.terms.overlay,
                  "draw on the picture: wireframe,vertices,normals,lights,light-vectors=X,Y");
  int orbit_frames = 0;
  bool orbit = false;
  CLI::Option* orbit_flag =
      render_cmd->add_flag("--orbit", orbit, "a camera flight: --frames pictures turning about the target, OUT-0000.png ...");
  render_cmd->add_option("--frames", orbit_frames, "frames of the --orbit (a full turn)")->check(CLI::Range(1, 100000))->needs(orbit_flag);

  shadelab::cli::BakeCommandOptions bake;
  CLI::App* bake_cmd = app.add_subcommand("bake", "store a scene's diffuse, view-independent light at its vertices (.ply or .glb)");
  bake_cmd->add_option("scene", bake.scene, "a scene file, model or built-in name (default: showcase)");
  bake_cmd->add_option("-o,--out", bake.output, "output mesh: .ply or .glb")->required();
  bake_cmd->add_flag("-q,--quiet", bake.quiet, "print nothing on success");
  bake_cmd->add_option("--tolerance", bake.tolerance, "split an edge whose midpoint's light differs from its ends' mean by more (linear radiance)")
      ->check(kFinite & CLI::PositiveNumber);
  bake_cmd->add_option("--subdivisions", bake.max_depth, "at most this many cuts of an input triangle (each makes four)")->check(CLI::Range(0, 12));
  bake_cmd->add_option("--max-output-triangles", bake.max_triangles, "the triangle budget of the baked mesh")->check(CLI::Range(1, 50'000'000));
  bake_cmd->add_flag("--indirect", bake.indirect, "add the path tracer's indirect light (--max-depth, --seed)");
  bake_cmd->add_option("--indirect-samples", bake.indirect_samples, "paths per vertex for --indirect (default 64)")
      ->check(CLI::Range(1, 1 << 16));
  add_settings_flags(*bake_cmd, bake.settings);
  add_limit_flags(*bake_cmd, limits);

  shadelab::cli::SheetOptions sheet;
  CLI::App* sheet_cmd = app.add_subcommand("sheet", "render a labelled grid: lighting models x shading models");
  sheet_cmd->add_option("scene", sheet.scene, "a scene file, model or built-in name (default: showcase)");
  sheet_cmd->add_option("-o,--out", sheet.output, "output image")->required();
  sheet_cmd->add_option("--rows", sheet.lighting, "lighting models, one row each")
      ->check(CLI::IsMember(shadelab::lighting_model_names()));
  sheet_cmd->add_option("--columns", sheet.shading, "shading models, one column each")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
  sheet_cmd->add_option("--cell-width", sheet.cell_width, "width of one render")->check(CLI::Range(16, 4096));
  sheet_cmd->add_option("--cell-height", sheet.cell_height, "height of one render")->check(CLI::Range(16, 4096));
  add_settings_flags(*sheet_cmd, sheet.settings);
  add_limit_flags(*sheet_cmd, limits);

  app.add_subcommand("scenes", "list the built-in scenes and the scene files of the library (lecture/...)");

  // profile, compare, diff: seeing why (cli/tool_commands.hpp).
  shadelab::cli::ProfileCommandOptions profile;
  CLI::App* profile_cmd = app.add_subcommand("profile", "plot or tabulate the radiance along a row, column or line of a render");
  profile_cmd->add_option("scene", profile.scene, "a scene file, model or built-in name (default: showcase)");
  profile_cmd->add_option("-o,--out", profile.output, "output: .csv (a table), .svg or .png (a plot)")->required();
  optional_option(*profile_cmd, "--row", profile.row, "the pixels of row Y (0 = top)");
  optional_option(*profile_cmd, "--column", profile.column, "the pixels of column X (0 = left)");
  profile_cmd->add_option("--line", profile.line, "the pixels from (X0, Y0) to (X1, Y1), ends included")
      ->delimiter(',')->expected(4)->type_name("X0,Y0,X1,Y1");
  profile_cmd->add_flag("--terms", profile.terms, "also the ambient, diffuse, specular and emission terms (one render each)");
  profile_cmd->add_flag("--derivative", profile.derivative, "CSV: add the first difference dr,dg,db (plots always show it)");
  profile_cmd->add_flag("-q,--quiet", profile.quiet, "print nothing on success");
  add_settings_flags(*profile_cmd, profile.settings);

  shadelab::cli::CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "a labelled contact sheet of one scene along axes: lighting, shading, backend, --vary");
  compare_cmd->add_option("scene", compare.scene, "a scene file, model or built-in name (default: showcase)");
  compare_cmd->add_option("-o,--out", compare.output, "output image")->required();
  compare_cmd->add_option("--lighting", compare.lighting, "lighting models along an axis: lambert,phong,blinn-phong,gl,none")
      ->delimiter(',');
  compare_cmd->add_option("--shading", compare.shading, "shading models along an axis: flat,gouraud,phong")->delimiter(',');
  compare_cmd->add_option("--backend", compare.backend, "back ends along an axis: raster,ray,path")->delimiter(',');
  compare_cmd->add_option("--vary", compare.vary,
                          "an axis of edits: material[.i].FIELD=5,20,80 or light[i].FIELD=X,Y,Z;X,Y,Z (repeatable)");
  compare_cmd->add_flag("-q,--quiet", compare.quiet, "print nothing on success");
  add_settings_flags(*compare_cmd, compare.settings, false);

  shadelab::cli::DiffOptions diff;
  CLI::App* diff_cmd = app.add_subcommand("diff", "RMSE, PSNR and max error of two images, and a false-colour picture of |a - b|");
  diff_cmd->add_option("a", diff.a, "an image: .png .ppm .pfm .exr")->required();
  diff_cmd->add_option("b", diff.b, "the image to compare it with, of the same size")->required();
  diff_cmd->add_option("-o,--out", diff.output, "false-colour difference picture (viridis, with a scale bar)");
  diff_cmd->add_option("--tolerance", diff.tolerance, "a pixel is over when a channel differs by more (0..1, default 0.01)")
      ->check(kFinite & CLI::NonNegativeNumber);
  optional_option(*diff_cmd, "--scale", diff.scale, "the difference at the top of the colour map (default: the largest)")
      ->check(kFinite & CLI::PositiveNumber);
  diff_cmd->add_flag("--json", diff.json, "print one JSON object: rmse, psnr, max, over_tolerance, ...");
  diff_cmd->add_flag("-q,--quiet", diff.quiet, "print nothing but errors");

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
  add_limit_flags(*bench_cmd, limits);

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
  add_limit_flags(*info_cmd, limits);

  // CLI11 would call a misspelt command a missing one; name it instead.
  if (argc > 1 && argv[1][0] != '-' && !known_command(app, argv[1])) {
    std::fprintf(stderr, "shadelab: unknown command '%s'; expected render, sheet, compare, profile, diff, explain, bake, scenes, info or bench (see shadelab --help)\n",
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
    std::fprintf(stderr, "shadelab: %s (see shadelab --help)\n", shadelab::printable(e.what(), 300).c_str());
    return 2;
  }

  shadelab::set_input_limits(limits);
  using namespace shadelab::cli;
  if (render_cmd->parsed() && orbit)
    return guarded("render", [&] { return orbit_command(render, orbit_frames > 0 ? orbit_frames : 36); });
  if (render_cmd->parsed()) return guarded("render", [&] { return render_command(render); });
  if (bake_cmd->parsed()) return guarded("bake", [&] { return bake_command(bake); });
  if (sheet_cmd->parsed()) return guarded("sheet", [&] { return sheet_command(sheet); });
  if (bench_cmd->parsed()) return guarded("bench", [&] { return bench_command(bench); });
  if (profile_cmd->parsed()) return guarded("profile", [&] { return profile_command(profile); });
  if (compare_cmd->parsed()) {
    // The axes in the order they were typed: the first makes the rows.
    for (const CLI::Option* o : compare_cmd->parse_order()) {
      const std::string name = o->get_name().substr(2);  // "--lighting" -> "lighting"
      if (name != "lighting" && name != "shading" && name != "backend" && name != "vary") continue;
      if (name == "vary" || std::find(compare.axis_order.begin(), compare.axis_order.end(), name) == compare.axis_order.end())
        compare.axis_order.push_back(name);
    }
    return guarded("compare", [&] { return compare_command(compare); });
  }
  if (diff_cmd->parsed()) return guarded("diff", [&] { return diff_command(diff); });
  if (explain_cmd->parsed()) return guarded("explain", [&] { return explain_command(explain); });
  if (info_cmd->parsed()) return guarded("info", [&] { return info_command(info_file, info_up); });
  return guarded("scenes", [] { return scenes_command(); });
}
