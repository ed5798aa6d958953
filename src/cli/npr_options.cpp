#include "cli/npr_options.hpp"

#include <fmt/format.h>

#include "shadelab/core/error.hpp"

namespace shadelab::cli {

void apply_npr_overrides(const NprOverrides& o, RenderSettings& s) {
  if (o.bands) {
    if (*o.bands < 1 || *o.bands > kMaxToonBands)
      throw InputError({}, "--bands", fmt::format("{} is out of range; expected 1..{}", *o.bands, kMaxToonBands));
    s.toon_bands = *o.bands;
  }
  if (o.rim) s.toon_rim = *o.rim;
  const bool any_outline = o.outline_width || o.crease_angle || o.outline_colour;
  if (o.outline_width) {
    if (*o.outline_width < 1 || *o.outline_width > kMaxOutlineWidth)
      throw InputError({}, "--outline-width",
                       fmt::format("{} pixels is out of range; expected 1..{}", *o.outline_width, kMaxOutlineWidth));
    s.outline.width = *o.outline_width;
  }
  if (o.crease_angle) {
    if (!(*o.crease_angle >= 0.0f && *o.crease_angle <= 180.0f))
      throw InputError({}, "--crease-angle", fmt::format("{} degrees is out of range; expected 0..180", *o.crease_angle));
    s.outline.crease_angle = *o.crease_angle;
  }
  if (o.outline_colour) s.outline.colour = *o.outline_colour;
  if (any_outline) s.outline.enabled = true;
  if (o.outline && !*o.outline) {
    if (any_outline)
      throw InputError({}, "--no-outline", "cannot be combined with --outline, --outline-width, --crease-angle or --outline-color");
    s.outline.enabled = false;
  }
}

}  // namespace shadelab::cli
