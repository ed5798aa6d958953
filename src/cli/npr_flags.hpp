// cli/npr_flags.hpp — the toon, gooch and outline flags, bound with CLI11 (included by main.cpp only,
// which keeps CLI11 to one translation unit).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "cli/npr_options.hpp"

namespace shadelab::cli {

inline void add_npr_flags(CLI::App& app, NprOverrides& o) {
  const auto width = [&o](int w) { o.outline_width = w; };
  app.add_option_function<int>("--bands", [&o](int n) { o.bands = n; },
                               "toon: lit steps of the cosine, 1..64 (default 4; 1 = a hard terminator)")
      ->check(CLI::Range(1, kMaxToonBands));
  app.add_flag_function("--rim,!--no-rim", [&o](std::int64_t n) { o.rim = n > 0; },
                        "toon: a rim highlight along the lit part of the silhouette");
  app.add_option_function<int>("--outline", width, "draw silhouette and crease lines this many pixels wide (e.g. 1 or 2)")
      ->check(CLI::Range(1, kMaxOutlineWidth));
  app.add_option_function<int>("--outline-width", width, "the same: the outline's width in pixels")
      ->check(CLI::Range(1, kMaxOutlineWidth));
  app.add_option_function<float>("--crease-angle", [&o](float a) { o.crease_angle = a; },
                                 "outline: normals further apart than this many degrees are a crease (default 40)")
      ->check(CLI::Range(0.0f, 180.0f));
  app.add_option_function<std::vector<float>>(
         "--outline-color", [&o](const std::vector<float>& v) { o.outline_colour = Vec3(v[0], v[1], v[2]); },
         "outline colour, linear RGB (default 0 0 0, black)")
      ->expected(3)
      ->type_name("R G B");
  app.add_flag_function("--no-outline", [&o](std::int64_t) { o.outline = false; }, "no outline, whatever the scene says");
}

}  // namespace shadelab::cli
