// shadelab/ray/surface_buffer.hpp — the ray caster's depth and face normal per pixel, for the outline.
#pragma once

#include "shadelab/image/outline.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

// One primary ray through each pixel centre, clipped to the near and far planes and culled as the ray
// caster's, writing the hit's eye-space depth (P − eye)·forward and the hit triangle's geometric normal.
SurfaceBuffer ray_surface_buffer(const Scene& scene, const RenderSettings& settings, const WorldGeometry& world);

}  // namespace shadelab
