// shadelab/raster/surface_buffer.hpp — the rasterizer's depth and face normal per pixel, for the outline.
#pragma once

#include "shadelab/image/outline.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

// Draws every object of `scene` once more, at settings.width × settings.height with one sample per pixel
// and settings.cull, writing at each pixel centre the eye-space depth (from the depth buffer's window z,
// through the inverse of the projection's depth mapping) and the world-space unit
// normal of the winning triangle's winding, normalize((p1 − p0) × (p2 − p0)) — as the ray caster's
// geometric normal.
SurfaceBuffer raster_surface_buffer(const Scene& scene, const RenderSettings& settings);

}  // namespace shadelab
