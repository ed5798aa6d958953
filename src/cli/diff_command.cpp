// cli/diff_command.cpp — `shadelab diff A B`: how far apart two pictures are, in numbers and in false colour.
#include <filesystem>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/tool_commands.hpp"
#include "shadelab/image/compare.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/tools/diff.hpp"

namespace shadelab::cli {

int diff_command(const DiffOptions& options) {
  if (!options.output.empty()) image_format_for(options.output);
  if (!(options.tolerance >= 0.0f) || !std::isfinite(options.tolerance))
    throw InputError({}, "--tolerance", "expected a finite number of 0 or more (0..1 scale)");
  const Image a = read_image(options.a), b = read_image(options.b);
  if (a.width != b.width || a.height != b.height)
    throw InputError(options.b, "", fmt::format("the images differ in size: this one is {}x{}, {} is {}x{}", b.width, b.height,
                                                std::filesystem::path(options.a).filename().string(), a.width, a.height));
  const ImageDifference d = compare_images(a, b, options.tolerance);
  const double p = psnr(d.rmse);
  if (options.scale && !(*options.scale > 0.0f && std::isfinite(*options.scale)))
    throw InputError({}, "--scale", "expected a finite number above 0");
  const float scale = options.scale.value_or(d.max_abs > 0 && std::isfinite(d.max_abs) ? d.max_abs : 1.0f);
  if (!options.output.empty())
    write_image(options.output, false_colour_difference(a, b, scale), EncodeSettings{0.0f, OutputEncoding::linear});
  if (options.json) {
    nlohmann::json report = {{"a", options.a},
                             {"b", options.b},
                             {"width", a.width},
                             {"height", a.height},
                             {"rmse", d.rmse},
                             {"psnr", std::isfinite(p) ? nlohmann::json(p) : nlohmann::json(nullptr)},
                             {"max", d.max_abs},
                             {"mean", d.mean_abs},
                             {"tolerance", options.tolerance},
                             {"over_tolerance", d.fraction_over},
                             {"pixels_over", d.pixels_over}};
    if (!options.output.empty()) report["output"] = options.output;
    std::printf("%s\n", report.dump().c_str());
  } else if (!options.quiet) {
    std::printf("RMSE %.6g  PSNR %s  max %.6g  over tolerance %.4g%% of pixels (%ld of %d, tolerance %g)\n", d.rmse,
                std::isfinite(p) ? fmt::format("{:.2f} dB", p).c_str() : "inf (identical)", d.max_abs, 100.0 * d.fraction_over,
                d.pixels_over, a.width * a.height, options.tolerance);
    if (!options.output.empty()) std::printf("shadelab: wrote %s\n", options.output.c_str());
  }
  return 0;
}

}  // namespace shadelab::cli
