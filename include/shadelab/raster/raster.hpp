// shadelab/raster/raster.hpp — the rasterizer back end as the render module calls it.
//
// render_raster() picks a built-in shader (shaders.hpp) and draws every object with the pipeline
// (pipeline.hpp); a program with its own shaders calls draw() from pipeline.hpp directly.
#pragma once

#include "shadelab/image/image.hpp"
#include "shadelab/raster/shadow_map.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

// Renders `scene` with the built-in shaders for settings.lighting and settings.shading; with
// settings.shadows, with shadow maps of the sizes in `shadow_options` (shadow_map.hpp).
Image render_raster(const Scene& scene, const RenderSettings& settings, const ShadowMapOptions& shadow_options = {});

}  // namespace shadelab
