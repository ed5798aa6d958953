// shadelab/ray/ray_caster.hpp — the ray back end (`--backend ray`): one primary ray per pixel
// through the same pinhole the rasterizer projects through, shaded by the one shading core.
//
// Owns: primary rays, facing and culling, where shade() is called for flat / Gouraud / Phong
// shading, and shadow rays. Must not touch: the lighting models themselves (shading/lighting.hpp),
// the rasterizer, image encoding.
#pragma once

#include <cstdint>
#include <span>

#include "shadelab/image/image.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/shading/lighting.hpp"

namespace shadelab {

// Renders `scene` with settings.lighting and settings.shading, one ray through the centre
// (x + 0.5, y + 0.5) of every pixel, clipped to the camera's near and far planes like the rasterizer.
// With settings.shadows, each light's diffuse and specular terms count only where a shadow ray
// reaches it from the pixel's hit point; its ambient term a_l never is shadowed. Visibility is a
// property of the pixel's point even where lighting is not: with flat and Gouraud shading a pixel that
// some light does not reach takes the centroid's (or the vertices', interpolated) colour lit by the
// lights it does reach. Bit-identical for any settings.threads.
Image render_ray(const Scene& scene, const RenderSettings& settings);

// Whether the light is unoccluded from surface point p, seen from the side of the geometric normal ng:
// a shadow ray from p, offset off the surface along ng, to the light's position, or to infinity for a
// directional light. A light on the other side of the surface is blocked by the surface itself.
bool light_visible(const WorldGeometry& world, Vec3 p, Vec3 ng, float magnitude, const ShadingLight& light);

// `lights` with the diffuse and specular of every light whose bit in `visible` is 0 set to zero,
// written into `out` (same size): the lights as a shadowed point sees them. Ambient stays.
void mask_lights(std::span<const ShadingLight> lights, std::span<const std::uint8_t> visible,
                 std::span<ShadingLight> out);

}  // namespace shadelab
