// cli/profile_command.cpp — `shadelab profile`: the radiance along a row, a column or a line.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "cli/progress.hpp"
#include "cli/commands.hpp"
#include "cli/tool_commands.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/shading/lighting.hpp"
#include "shadelab/tools/plot.hpp"
#include "shadelab/tools/profile.hpp"
#include "shadelab/tools/text.hpp"

namespace shadelab::cli {
namespace {

enum class ProfileFormat { csv, svg, picture };

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

ProfileFormat profile_format(const std::string& output) {
  if (output.empty()) throw InputError({}, "-o", "an output file is required (e.g. -o profile.csv, .svg or .png)");
  const std::string ext = lower_extension(output);
  if (ext == ".csv") return ProfileFormat::csv;
  if (ext == ".svg") return ProfileFormat::svg;
  if (ext == ".png" || ext == ".ppm") return ProfileFormat::picture;
  throw InputError(output, "-o", fmt::format("'{}' is not a profile format; expected .csv, .svg or .png", ext));
}

ProfileLine chosen_line(const ProfileCommandOptions& o, const RenderSettings& s, std::string& description) {
  const int given = (o.row ? 1 : 0) + (o.column ? 1 : 0) + (o.line.empty() ? 0 : 1);
  if (given != 1)
    throw InputError({}, "--row/--column/--line", "give exactly one of --row Y, --column X or --line X0,Y0,X1,Y1");
  if (o.row) {
    description = fmt::format("row {}", *o.row);
    return profile_row(*o.row, s.width);
  }
  if (o.column) {
    description = fmt::format("column {}", *o.column);
    return profile_column(*o.column, s.height);
  }
  if (o.line.size() != 4) throw InputError({}, "--line", "expected four numbers X0,Y0,X1,Y1");
  description = fmt::format("line ({}, {})\u2013({}, {})", o.line[0], o.line[1], o.line[2], o.line[3]);
  return {o.line[0], o.line[1], o.line[2], o.line[3]};
}

}  // namespace

int profile_command(const ProfileCommandOptions& options) {
  const ProfileFormat format = profile_format(options.output);
  Scene scene = load_viewed_scene(options.scene, ViewOptions{}, options.settings);
  validate_scene(scene);
  require_replaceable_file(options.output);
  check_output_is_not_an_input(options.output, scene);
  RenderSettings settings = scene.settings;
  apply_overrides(options.settings, settings);
  validate_settings(settings);
  std::string where;
  ProfileOptions profile_options;
  profile_options.line = chosen_line(options, settings, where);
  profile_options.terms = options.terms;
  // Radiance as rendered unless --encoding or --exposure asks for the values a picture would hold.
  profile_options.encoding = EncodeSettings{settings.exposure, settings.output.value_or(OutputEncoding::linear)};
  if (!options.quiet) {
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "shadelab: warning: %s\n", w.c_str());
    for (const std::string& w : lighting_warnings(scene, settings)) std::fprintf(stderr, "shadelab: warning: %s\n", w.c_str());
    if (format != ProfileFormat::csv && !real_font_available())
      std::fprintf(stderr, "shadelab: warning: font %s not found (install fonts-dejavu-core); labels use the bitmap font\n",
                   font_path().c_str());
  }
  Progress progress(Progress::mode_for(options.quiet));
  const int renders = options.terms ? 5 : 1;
  progress.begin("rendering", renders, renders == 1 ? "render" : "renders (the picture and its four terms)");
  const Profile profile = measure_profile(scene, settings, profile_options);
  progress.update(renders);
  progress.end();

  const std::string title = fmt::format("{} of {}", where, std::filesystem::path(scene.name).filename().string());
  if (format == ProfileFormat::csv) {
    write_file_atomically(options.output, profile_csv(profile, options.derivative));
  } else {
    Plot plot = profile_plot(profile, title);
    plot.x_label += fmt::format(" \u2014 {} lighting, {} shading, {}", to_string(settings.lighting),
                                to_string(settings.shading), to_string(settings.backend));
    const Drawing drawing = layout_plot(plot);
    if (format == ProfileFormat::svg)
      write_file_atomically(options.output, to_svg(drawing));
    else
      write_image(options.output, rasterize(drawing), EncodeSettings{0.0f, OutputEncoding::linear});
  }
  if (!options.quiet)
    std::printf("shadelab: wrote %s (%zu samples along the %s, %dx%d, %s)\n", options.output.c_str(), profile.samples.size(),
                where.c_str(), settings.width, settings.height, profile.linear ? "linear radiance" : "encoded values");
  return 0;
}

}  // namespace shadelab::cli
