// cli/commands.hpp — what each `shadelab` subcommand does, apart from parsing its arguments.
//
// main.cpp owns the argument parser (CLI11, kept to that one translation unit for build time);
// these functions own the work and the messages. Each returns the process exit code:
// 0 success, 2 bad input (one line on stderr), 1 an internal error.
#pragma once

#include <cstdint>
#include <cstdio>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "cli/npr_options.hpp"
#include "shadelab/core/error.hpp"
#include "shadelab/core/math.hpp"
#include "shadelab/scene/framing.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/scene/settings.hpp"
#include "cli/terms_overlay_options.hpp"

namespace shadelab::cli {

// A command line's settings: each one given overrides the scene's own.
struct SettingsOverrides {
  std::optional<int> width, height, threads, samples_per_pixel, max_depth, samples;
  std::optional<std::uint64_t> seed;
  std::optional<bool> shadows, transparent;
  std::optional<std::string> lighting, shading, backend, cull, encoding, path_brdf, accelerator;
  std::optional<Vec3> ambient, background;
  std::optional<bool> local_viewer, two_sided;
  std::optional<float> exposure;
  NprOverrides npr;  // --bands, --rim, --outline ... (npr_options.hpp)
  std::optional<float> patch_size, radiosity_threshold;  // the radiosity back end
};

// Applies `overrides` to `settings`; throws InputError naming the flag for a bad value.
void apply_overrides(const SettingsOverrides& overrides, RenderSettings& settings);

// How to look at and budget a scene.
struct ViewOptions {
  bool orthographic = false;               // glOrtho; without a new view direction, with the same framing
  std::optional<std::string> view;         // front, back, left, right, top, bottom, iso (framing.hpp)
  std::optional<double> azimuth, elevation;  // degrees; either alone keeps the other's default
  bool camera_from_file = false;           // a model file's first camera
  std::optional<std::string> up;           // a model file's up axis, "y" or "z" (default: the format's)
};
// The direction `view` asks to frame from, if any; throws InputError for an unknown name or for
// --view together with --azimuth/--elevation.
std::optional<ViewDirection> view_direction(const ViewOptions& view);
// Loads what the user named and points its camera as `view` says, for a picture of `aspect`
// (width/height): a model file is framed (or seen through its own camera) and lit around that camera;
// a scene file or built-in keeps its camera unless a direction is given, which re-frames it. Throws
// InputError when the scene is over budget or the options do not fit the scene.
Scene load_viewed_scene(const std::string& name, const ViewOptions& view, const SettingsOverrides& overrides);

struct RenderOptions {
  std::string scene = "showcase";
  std::string output;
  SettingsOverrides settings;
  ViewOptions view;
  std::optional<double> max_seconds;  // the path tracer stops (a valid picture) after this long
  bool quiet = false;
  bool json = false;  // one JSON object on stdout instead of the "wrote" line
  TermsOverlayOptions terms;  // --output-terms, --aov, --overlay (terms_overlay_options.hpp)
};
int render_command(const RenderOptions& options);

struct SheetOptions {
  std::string scene = "showcase";
  std::string output;
  SettingsOverrides settings;
  std::vector<std::string> lighting{"lambert", "phong", "blinn-phong"};
  std::vector<std::string> shading{"flat", "gouraud", "phong"};
  int cell_width = 320, cell_height = 240;
};
int sheet_command(const SheetOptions& options);

int scenes_command();

// `shadelab bench [SCENE]`: SCENE loaded and prepared once, then `frames` frames timed after `warmups`;
// without SCENE, the named workloads (tools/bench.hpp) as a table.
struct BenchOptions {
  std::string scene;               // a scene file, model file or built-in; empty = the named workloads
  std::optional<int> frames;       // default 15 for SCENE (after 3 warm-ups), 5 per workload (after 1)
  std::optional<int> warmups;
  bool quick = false;              // the named workloads at 10k triangles only
  bool json = false;               // one JSON object on stdout
  SettingsOverrides settings;      // --backend, --threads, --shading, --shadows ...
};
int bench_command(const BenchOptions& options);

// `shadelab info FILE`: what a model file holds (counts, world bounds, per-mesh lines, warnings).
// `up` ("y" or "z") is the file's up axis, as for render (default: the format's).
int info_command(const std::string& path, const std::optional<std::string>& up = std::nullopt);

// `shadelab explain SCENE --pixel X,Y`: every number behind one pixel of the render (tools/explain.hpp), as
// text or (json) one JSON object.
struct ExplainOptions {
  std::string scene = "showcase";
  std::string pixel;  // "X,Y", checked by explain_command
  bool json = false;
  SettingsOverrides settings;
};
int explain_command(const ExplainOptions& options);

// Runs `body`, turning InputError into one line "shadelab COMMAND: <message>" and exit code 2.
template <class Body>
int guarded(const char* command, Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "shadelab %s: %s\n", command, e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "shadelab %s: out of memory\n", command);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shadelab %s: internal error: %s\n", command, e.what());
    return 1;
  }
}

// An output path a user gave: required, a known image extension, and never a device, FIFO or directory
// (InputError otherwise, before any work is done).
void check_output_path(const std::string& output);
// InputError when `output` is, by any name, one of the scene's input files (scene, models, textures).
void check_output_is_not_an_input(const std::string& output, const Scene& scene);

}  // namespace shadelab::cli
