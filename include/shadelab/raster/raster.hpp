// shadelab/raster/raster.hpp — the rasterizer back end as the render module calls it.
#pragma once

#include "shadelab/image/image.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

// Renders `scene` with the built-in shaders for settings.lighting and settings.shading.
Image render_raster(const Scene& scene, const RenderSettings& settings);

}  // namespace shadelab
