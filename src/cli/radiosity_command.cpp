#include "cli/radiosity_command.hpp"

#include <algorithm>
#include <cstdio>

#include <fmt/format.h>

#include "shadelab/image/io.hpp"
#include "shadelab/render/renderer.hpp"

namespace shadelab::cli {

std::string render_radiosity_progressively(const Scene& scene, const RenderSettings& settings,
                                           const std::string& output, bool quiet) {
  Renderer renderer(scene);
  constexpr int kEvery = 1000;  // a line per thousand shots: a handful for the Cornell box
  const RadiosityProgress progress = [quiet](const RadiosityReport& r) {
    if (!quiet) std::fprintf(stderr, "shadelab: radiosity: %d shots, %.2f%% of the power unshot\n", r.shots, 100.0 * r.unshot_fraction);
  };
  const RadiositySolution& solution = renderer.solve_radiosity(settings, progress, kEvery);
  const std::size_t patches = solution.patch_area.size();
  const std::string extra = fmt::format(", {} patches, {} shots, {:.2f}% unshot, solved in {:.2f} s", patches,
                                        solution.report.shots, 100.0 * solution.report.unshot_fraction, solution.seconds);
  write_image(output, renderer.render(settings), encode_settings(settings));
  return extra;
}

}  // namespace shadelab::cli
