#include "cli/terms_overlay_options.hpp"

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/image/io.hpp"

namespace shadelab::cli {
namespace {

std::string vec3_text(Vec3 v) { return fmt::format("({:.3f}, {:.3f}, {:.3f})", v.x, v.y, v.z); }

// DIR made (with its parents) before the render, so that a bad path fails before any pixel.
void make_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec))
    throw InputError(dir, "--output-terms", "cannot make this folder for the term images: " + ec.message());
}

void print_pixel_vectors(const PixelVectors& at) {
  std::printf("shadelab: pixel (%d, %d) sees P = %s: N = %s, V = %s\n", at.x, at.y, vec3_text(at.position).c_str(),
              vec3_text(at.normal).c_str(), vec3_text(at.to_eye).c_str());
  for (const LightVectors& l : at.lights)
    std::printf("shadelab:   light %d: L = %s, R = %s, H = %s, N·L = %.4f\n", l.light, vec3_text(l.to_light).c_str(),
                vec3_text(l.reflected).c_str(), vec3_text(l.half).c_str(), glm::dot(at.normal, l.to_light));
}

}  // namespace

std::optional<TermsOverlayPlan> plan_terms_overlay(const TermsOverlayOptions& options, const Scene& scene,
                                                   const RenderSettings& settings, const std::string& output) {
  if (!options.terms_dir && !options.aov && !options.overlay) return std::nullopt;
  TermsOverlayPlan plan;
  if (options.overlay) {
    plan.overlay = parse_overlay_list(*options.overlay);
    check_overlay(plan.overlay, settings);
    if (settings.backend == Backend::path)
      throw InputError({}, "--overlay", "needs --backend raster or ray (the path tracer writes its picture as it goes)");
  }
  if (options.terms_dir || options.aov) {
    plan.terms = options.aov ? parse_term_list(*options.aov, scene) : all_terms(scene);
    if (settings.backend == Backend::path)
      throw InputError({}, options.aov ? "--aov" : "--output-terms",
                       "per-term images need --backend raster or ray: the path tracer's picture is not a sum of local terms");
    plan.with_exr = image_format_for(output) == ImageFormat::exr;
    if (options.terms_dir) {
      make_directory(*options.terms_dir);
      plan.prefix = (std::filesystem::path(*options.terms_dir) / "").string();
      plan.with_beauty = true;
    } else {
      plan.prefix = std::filesystem::path(output).replace_extension().string() + ".";
    }
  }
  return plan;
}

Image write_terms_and_overlay(const TermsOverlayPlan& plan, const Scene& scene, const RenderSettings& settings,
                              Image picture, bool quiet) {
  // The overlay first: a pixel that sees nothing fails before any file is written.
  Image overlaid = picture;
  const std::optional<PixelVectors> at = draw_overlays(overlaid, scene, settings, plan.overlay);
  if (!plan.terms.empty()) {
    const EncodeSettings linear{settings.exposure, OutputEncoding::linear};
    const EncodeSettings shown{settings.exposure, settings.output.value_or(OutputEncoding::srgb)};
    const EncodeSettings data{0.0f, OutputEncoding::linear};  // normal, depth, uv: the values themselves
    const auto write_all = [&](const std::string& name, const Image& image, bool geometry) {
      write_image(plan.prefix + name + ".pfm", image, geometry ? data : linear);
      if (plan.with_exr) write_image(plan.prefix + name + ".exr", image, geometry ? data : linear);
      write_image(plan.prefix + name + ".png", image, geometry ? data : shown);
    };
    std::vector<TermImage> terms = render_terms(scene, settings, plan.terms);
    if (plan.with_beauty) write_all("beauty", picture, false);
    for (const TermImage& t : terms) {
      write_all(t.name, t.image, t.geometry);
      if (!t.note.empty()) {
        write_file_atomically(plan.prefix + t.name + ".txt", t.note + "\n");
        if (!quiet) std::printf("shadelab: %s\n", t.note.c_str());
      }
    }
    if (!quiet)
      std::printf("shadelab: wrote %zu term images to %s*.pfm, *.png%s\n", terms.size() + (plan.with_beauty ? 1 : 0),
                  plan.prefix.c_str(), plan.with_exr ? ", *.exr" : "");
  }
  if (at && !quiet) print_pixel_vectors(*at);
  return overlaid;
}

}  // namespace shadelab::cli
