// shadelab/ray/surface_buffer.hpp — the ray caster's depth and face normal per pixel, for the outline.
#pragma once

#include "shadelab/image/outline.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

// One primary ray through each pixel centre, clipped to the near and far planes and culled as the ray
// caster's, writing the hit's window z (the camera's projection of the hit point, z_win = (z_clip/w_clip
// + 1)/2, what the rasterizer's depth buffer holds there) and the hit triangle's geometric normal.
SurfaceBuffer ray_surface_buffer(const Scene& scene, const RenderSettings& settings, const WorldGeometry& world);

}  // namespace shadelab
