#include "shadelab/render/render.hpp"

#include <string>

#include "shadelab/core/error.hpp"
#include "shadelab/raster/raster.hpp"
#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/ray/ray_caster.hpp"

namespace shadelab {

void validate_settings(const RenderSettings& s) {
  auto fail = [](const std::string& what) { throw InputError({}, "settings", what); };
  if (s.width < 1 || s.width > kMaxImageSide || s.height < 1 || s.height > kMaxImageSide)
    fail("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " is out of range; expected 1.." +
         std::to_string(kMaxImageSide) + " on each side");
  if (!is_finite(s.ambient) || !is_finite(s.background) || !std::isfinite(s.exposure))
    fail("ambient, background and exposure must be finite numbers");
  if (s.threads < 0 || s.threads > 1024) fail("threads must be between 0 (all cores) and 1024");
}

Image render(const Scene& scene, const RenderSettings& settings) {
  validate_settings(settings);
  switch (settings.backend) {
    case Backend::raster: return render_raster(scene, settings);
    case Backend::ray: return render_ray(scene, settings);
    case Backend::path: return render_path(scene, settings).image;
  }
  return {};
}

}  // namespace shadelab
