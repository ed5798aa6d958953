// src/render/render.cpp — render(scene, settings): checks the settings and renders one frame with a
// Renderer (renderer.cpp, which picks the back end and supersamples).
#include "shadelab/render/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"

namespace shadelab {
namespace {

// The side of the sample grid the back end is given: 1 for the path tracer.
int grid_side(const RenderSettings& s) { return s.backend == Backend::path ? 1 : supersampling_grid(s.samples); }

}  // namespace

void validate_settings(const RenderSettings& s) {
  auto fail = [](const std::string& what) { throw InputError({}, "settings", what); };
  if (s.width < 1 || s.width > kMaxImageSide || s.height < 1 || s.height > kMaxImageSide)
    fail("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " is out of range; expected 1.." +
         std::to_string(kMaxImageSide) + " on each side");
  if (!is_finite(s.ambient) || !is_finite(s.background) || !std::isfinite(s.exposure))
    fail("ambient, background and exposure must be finite numbers");
  if (glm::any(glm::lessThan(s.ambient, Vec3(0.0f))) || glm::any(glm::lessThan(s.background, Vec3(0.0f))))
    fail("ambient and background are colours: expected each channel 0 or more");
  if (s.threads < 0 || s.threads > 1024) fail("threads must be between 0 (all cores) and 1024");
  if (s.samples_per_pixel < 1 || s.max_depth < 1)
    fail(fmt::format("the path tracer needs at least 1 sample per pixel and a depth of 1; got spp {}, max_depth {}",
                     s.samples_per_pixel, s.max_depth));
  if (s.toon_bands < 1 || s.toon_bands > kMaxToonBands)
    fail(fmt::format("toon bands {} is out of range; expected 1..{}", s.toon_bands, kMaxToonBands));
  if (s.outline.width < 1 || s.outline.width > kMaxOutlineWidth || !(s.outline.crease_angle >= 0.0f) ||
      !(s.outline.crease_angle <= 180.0f) || !is_finite(s.outline.colour))
    fail(fmt::format("the outline needs a width of 1..{} pixels, a crease angle of 0..180 degrees and a finite colour",
                     kMaxOutlineWidth));
  if (s.backend == Backend::path && s.outline.enabled)
    fail("the outline is drawn by the raster and ray back ends; the path tracer has none (use --backend ray)");
  if (s.backend == Backend::path && s.path_brdf == PathBrdf::lecture &&
      (s.lighting == LightingModel::toon || s.lighting == LightingModel::gooch))
    fail(fmt::format("the path tracer's lecture BRDF takes lambert, phong, blinn-phong or gl, not {}: {} is a display "
                     "model, not a reflectance", to_string(s.lighting), to_string(s.lighting)));
  if (!(s.patch_size >= 0.0f) || !std::isfinite(s.patch_size) || !(s.radiosity_threshold > 0.0f) ||
      !(s.radiosity_threshold <= 1.0f))
    fail(fmt::format("radiosity needs a patch size of 0 (automatic) or more and a threshold in (0, 1]; got {}, {}",
                     s.patch_size, s.radiosity_threshold));
  if (supersampling_grid(s.samples) == 0)
    fail(fmt::format("samples {} is not a perfect square; expected 1, 4, 9, 16, ... up to {}", s.samples, kMaxSamples));
  const long long side = grid_side(s), big_w = side * s.width, big_h = side * s.height;
  if (big_w > kMaxImageSide || big_h > kMaxImageSide || big_w * big_h > kMaxSupersampledPixels)
    fail(fmt::format("{}x{} at {} samples per pixel renders {}x{} pixels, over the budget of {} on a side and {} "
                     "in all; use fewer samples or a smaller picture",
                     s.width, s.height, s.samples, big_w, big_h, kMaxImageSide, kMaxSupersampledPixels));
}

// The camera in the precision the renderers use (float): values a double accepts but float cannot hold
// apart give a black picture, not an error, unless they are refused here — whatever brought the camera
// (a scene file, a glTF camera, a framed model, the library).
//   eye, target, up finite; |target − eye| and |up × (target − eye)| clear of 0 relative to the scene's
//   scale; 1e-20 ≤ near < far, far/near ≤ 1e9 (beyond, the depth buffer holds no distinction); fov in (0, 180).
void validate_camera(const Scene& scene) {
  const Camera& c = scene.camera;
  auto fail = [&](const std::string& where, const std::string& what) { throw InputError(scene.name, "camera." + where, what); };
  if (!is_finite(c.eye) || !is_finite(c.target) || !is_finite(c.up)) fail("eye", "expected finite eye, target and up");
  const Vec3 forward = c.target - c.eye;
  const float distance = glm::length(forward);
  const float scale = std::max({glm::length(c.eye), glm::length(c.target), 1e-30f});
  if (!(distance > 1e-6f * scale) || !std::isfinite(distance))
    fail("target", fmt::format("the target is where the eye is (distance {:g}), expected them apart", distance));
  const float up_length = glm::length(c.up);
  if (!(up_length > 1e-20f) || !std::isfinite(up_length)) fail("up", fmt::format("the up vector has length {:g}, expected a direction", up_length));
  if (!(glm::length(glm::cross(forward / distance, c.up / up_length)) > 1e-6f))
    fail("up", "the up vector is parallel to the view direction, expected one across it");
  if (!(c.near >= 1e-20f) || !(c.far > c.near) || !std::isfinite(c.far) || c.far / c.near > 1e9f)
    fail("near", fmt::format("near {:g} and far {:g}: expected 1e-20 <= near < far and far/near at most 1e9", c.near, c.far));
  if (c.projection_type == Projection::perspective && !(c.fov_y > 0.0f && c.fov_y < 180.0f))
    fail("fov_y", fmt::format("fov_y {:g}: expected between 0 and 180 degrees", c.fov_y));
  if (c.projection_type == Projection::orthographic && !(c.height > 0.0f && std::isfinite(c.height)))
    fail("height", fmt::format("height {:g}: expected a positive size", c.height));
}

void validate_scene(const Scene& scene) {
  validate_object_indices(scene);  // first: every count below goes through them
  if (scene.triangle_count() == 0)
    throw InputError(scene.name, "objects",
                     "the scene has nothing to render: expected at least one object with triangles (a mesh or a primitive)");
  // Squared distances (dot products of positions) must stay finite in float: |coordinate| ≤ 1e18.
  const Bounds bounds = scene.bounds();
  const Vec3 far_corner = glm::max(glm::abs(bounds.min), glm::abs(bounds.max));
  const float extent = std::max({far_corner.x, far_corner.y, far_corner.z});
  if (!(extent <= 1e18f))
    throw InputError(scene.name, "objects",
                     fmt::format("the objects reach {:g} from the origin, past what single precision can square (1e18): "
                                 "expected smaller transforms or positions",
                                 extent));
  validate_camera(scene);
}

// render(scene, settings) is in renderer.cpp: a Renderer borrowing the scene for one frame.

}  // namespace shadelab
