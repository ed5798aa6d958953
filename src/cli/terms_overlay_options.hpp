// cli/terms_overlay_options.hpp — `render --output-terms DIR`, `--aov LIST` and `--overlay LIST`: the
// per-term images (tools/terms.hpp) written beside the render, and overlays (tools/overlay.hpp) drawn on it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/tools/overlay.hpp"
#include "shadelab/tools/terms.hpp"

namespace shadelab::cli {

struct TermsOverlayOptions {
  std::optional<std::string> terms_dir;  // --output-terms DIR: every term (or the --aov list) into DIR
  std::optional<std::string> aov;        // --aov LIST: these terms, beside the -o file unless DIR is given
  std::optional<std::string> overlay;    // --overlay LIST: drawn on the image written to -o
};

// What a render will write besides its picture, checked before the render.
struct TermsOverlayPlan {
  std::vector<TermRequest> terms;
  std::string prefix;       // DIR/ or the -o file's path without its extension, plus "."
  bool with_beauty = false; // --output-terms: DIR/beauty.pfm and .png, the render without overlays
  bool with_exr = false;    // -o is an .exr: each term as .exr too
  OverlayRequest overlay;
};

// Parses and checks the flags against the scene and settings (InputError: one line, exit code 2), and
// makes DIR; nothing when no flag was given.
std::optional<TermsOverlayPlan> plan_terms_overlay(const TermsOverlayOptions& options, const Scene& scene,
                                                   const RenderSettings& settings, const std::string& output);

// Writes the terms (and with --output-terms the plain render as beauty), then returns `picture` with the
// overlays drawn on it, for -o. Prints what it wrote unless `quiet`.
Image write_terms_and_overlay(const TermsOverlayPlan& plan, const Scene& scene, const RenderSettings& settings,
                              Image picture, bool quiet);

}  // namespace shadelab::cli
