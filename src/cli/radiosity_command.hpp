// cli/radiosity_command.hpp — `shadelab render --backend radiosity`: the solution with its progress lines.
#pragma once

#include <string>

#include "shadelab/scene/scene.hpp"

namespace shadelab::cli {

// Solves the scene's radiosity, printing a line every so many shots with the unshot fraction (nothing
// when quiet), draws it from the scene's camera and writes `output`. Returns the text the "wrote" line
// adds (patches, shots, seconds of the solution).
std::string render_radiosity_progressively(const Scene& scene, const RenderSettings& settings,
                                           const std::string& output, bool quiet);

}  // namespace shadelab::cli
