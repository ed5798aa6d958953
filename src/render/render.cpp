// src/render/render.cpp — render(scene, settings): checks the settings, picks the back end, and
// anti-aliases by supersampling.
//
// Supersampling is done here, once, for every back end that takes one sample per pixel (raster, ray):
// the scene is rendered at s× the width and height, which puts s × s samples on a regular grid inside
// each pixel (at ((i + ½)/s, (j + ½)/s)), and each s × s block is box-filtered down to one pixel. The
// path tracer already jitters its samples_per_pixel inside each pixel, so it ignores `samples`.
#include "shadelab/render/render.hpp"

#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/raster/raster.hpp"
#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/ray/ray_caster.hpp"

namespace shadelab {
namespace {

// The side of the sample grid the back end is given: 1 for the path tracer.
int grid_side(const RenderSettings& s) { return s.backend == Backend::path ? 1 : supersampling_grid(s.samples); }

Image render_once(const Scene& scene, const RenderSettings& settings) {
  switch (settings.backend) {
    case Backend::raster: return render_raster(scene, settings);
    case Backend::ray: return render_ray(scene, settings);
    case Backend::path: return render_path(scene, settings).image;
  }
  return {};
}

// Box filter of s × s blocks. With coverage, colour is averaged over the covered samples only
// (Σαc / Σα: the edge of a white object on any background stays white, not premultiplied) and
// coverage is averaged over all of them; a block with no coverage keeps the plain average, the
// background.
Image downsample(const Image& big, int s) {
  const int width = big.width / s, height = big.height / s;
  Image out(width, height);
  const bool coverage = big.has_alpha() && big.alpha.size() == big.pixels.size();
  if (coverage) out.alpha.assign(out.pixels.size(), 0.0f);
  const double n = static_cast<double>(s) * s;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      DVec3 plain(0.0), covered(0.0);
      double alpha = 0.0;
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i) {
          const std::size_t k = big.index(x * s + i, y * s + j);
          const DVec3 c(big.pixels[k]);
          plain += c;
          if (coverage) {
            alpha += big.alpha[k];
            covered += static_cast<double>(big.alpha[k]) * c;
          }
        }
      const std::size_t o = out.index(x, y);
      out.pixels[o] = Vec3(coverage && alpha > 0.0 ? covered / alpha : plain / n);
      if (coverage) out.alpha[o] = static_cast<float>(alpha / n);
    }
  return out;
}

}  // namespace

void validate_settings(const RenderSettings& s) {
  auto fail = [](const std::string& what) { throw InputError({}, "settings", what); };
  if (s.width < 1 || s.width > kMaxImageSide || s.height < 1 || s.height > kMaxImageSide)
    fail("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " is out of range; expected 1.." +
         std::to_string(kMaxImageSide) + " on each side");
  if (!is_finite(s.ambient) || !is_finite(s.background) || !std::isfinite(s.exposure))
    fail("ambient, background and exposure must be finite numbers");
  if (s.threads < 0 || s.threads > 1024) fail("threads must be between 0 (all cores) and 1024");
  if (s.samples_per_pixel < 1 || s.max_depth < 1)
    fail(fmt::format("the path tracer needs at least 1 sample per pixel and a depth of 1; got spp {}, max_depth {}",
                     s.samples_per_pixel, s.max_depth));
  if (supersampling_grid(s.samples) == 0)
    fail(fmt::format("samples {} is not a perfect square; expected 1, 4, 9, 16, ... up to {}", s.samples, kMaxSamples));
  const long long side = grid_side(s), big_w = side * s.width, big_h = side * s.height;
  if (big_w > kMaxImageSide || big_h > kMaxImageSide || big_w * big_h > kMaxSupersampledPixels)
    fail(fmt::format("{}x{} at {} samples per pixel renders {}x{} pixels, over the budget of {} on a side and {} "
                     "in all; use fewer samples or a smaller picture",
                     s.width, s.height, s.samples, big_w, big_h, kMaxImageSide, kMaxSupersampledPixels));
}

void validate_scene(const Scene& scene) {
  if (scene.triangle_count() == 0)
    throw InputError(scene.name, "objects",
                     "the scene has nothing to render: expected at least one object with triangles (a mesh or a primitive)");
}

Image render(const Scene& scene, const RenderSettings& settings) {
  validate_scene(scene);
  validate_settings(settings);
  const int s = grid_side(settings);
  if (s == 1) return render_once(scene, settings);
  RenderSettings big = settings;
  big.width *= s;
  big.height *= s;
  big.samples = 1;
  return downsample(render_once(scene, big), s);
}

}  // namespace shadelab
