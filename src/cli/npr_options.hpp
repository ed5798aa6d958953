// cli/npr_options.hpp — the command line's toon, gooch and outline settings (kept apart from
// commands.cpp): what was given, and how it overrides the scene's settings.
#pragma once

#include <optional>

#include "shadelab/core/math.hpp"
#include "shadelab/scene/settings.hpp"

namespace shadelab::cli {

struct NprOverrides {
  std::optional<int> bands;              // --bands N
  std::optional<bool> rim;               // --rim / --no-rim
  std::optional<int> outline_width;      // --outline W, --outline-width W
  std::optional<float> crease_angle;     // --crease-angle DEG
  std::optional<Vec3> outline_colour;    // --outline-color R G B
  std::optional<bool> outline;           // --no-outline (false)
};

// Any of --outline, --outline-width, --crease-angle or --outline-color turns the outline on; --no-outline
// turns a scene's off. Throws InputError naming the flag for a value out of range.
void apply_npr_overrides(const NprOverrides& overrides, RenderSettings& settings);

}  // namespace shadelab::cli
