// shadelab/ray/ray_caster.hpp — the ray back end (`--backend ray`): one primary ray per pixel
// through the same pinhole the rasterizer projects through, shaded by the one shading core.
//
// Owns: primary rays, facing and culling, where shade() is called for flat / Gouraud / Phong
// shading, and shadow rays. Must not touch: the lighting models themselves (shading/lighting.hpp),
// the rasterizer, image encoding.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/ray/visibility.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/shading/lighting.hpp"
#include "shadelab/shading/surface.hpp"
#include "shadelab/shading/texture.hpp"

namespace shadelab {

// Renders `scene` with settings.lighting and settings.shading, one ray through the centre
// (x + 0.5, y + 0.5) of every pixel, clipped to the camera's near and far planes like the rasterizer.
// With settings.shadows, each light's diffuse and specular terms count only where a shadow ray
// reaches it from the pixel's hit point — moved onto the vertex normals' smooth surface wherever vertex
// normals light it (ShadowOrigin, ray/visibility.hpp); its ambient term a_l never is shadowed. Visibility is a
// property of the pixel's point even where lighting is not: with flat and Gouraud shading a pixel that
// some light does not reach takes the centroid's (or the vertices', interpolated) colour lit by the
// lights it does reach. Bit-identical for any settings.threads.
// Textures: loaded first (load_textures: a bad file throws InputError before any ray), then sampled at
// each hit as the rasterizer samples them (shading/surface.hpp), with the mip level from ray
// differentials (camera_differentials below).
Image render_ray(const Scene& scene, const RenderSettings& settings);
// The same with textures already loaded (a filter other than trilinear, a model's embedded images).
Image render_ray(const Scene& scene, const RenderSettings& settings, const TextureSet& textures);
// The same with the world geometry already built (build_world_geometry of this scene's meshes and
// objects: the camera, lights and materials may have changed since, not the geometry).
Image render_ray(const Scene& scene, const RenderSettings& settings, const TextureSet& textures,
                 const WorldGeometry& world);

// What the ray back end did at one pixel, for `shadelab explain`: the hit and what its shading read.
struct RayPixelRecord {
  bool hit = false;             // false: the background
  std::size_t triangle = 0;     // in WorldGeometry order (objects in order, each mesh's triangles in order)
  Vec3 barycentric{0.0f};
  Vec3 position{0.0f};          // world
  bool front_facing = true;     // the geometric normal faces the ray
  bool back_side = false;       // lit with the back material and the flipped normal (two_sided on a back face)
  Vec3 normal{0.0f};            // Phong shading: the interpolated, renormalised normal (before any map)
  Vec3 centroid{0.0f};          // the triangle's centroid, where flat shading lit it (with world.flat_normals)
  bool textured = false;        // shaded by the textured path (maps or vertex colours)
  std::optional<TexturedSide> textured_side;  // textured Phong: the side's colours and normal after the maps
  std::vector<float> visibility;  // with shadows: each light's shadow ray, 1 reached, 0 blocked; else empty
  Vec3 colour{0.0f};            // the pixel's colour, as render_ray() writes it
};
// The same rays render_ray(scene, settings, textures, world) traces through `pixels`, recorded.
std::vector<RayPixelRecord> probe_ray(const Scene& scene, const RenderSettings& settings, const TextureSet& textures,
                                      const WorldGeometry& world, std::span<const PixelCoord> pixels);

// Ray differentials of the camera's primary rays (Igehy 1999), per pixel step in x and y. Perspective:
// the ray through pixel (x, y) is eye + t·d(x, y) with d = R·(X·tan(fov/2)·aspect, Y·tan(fov/2), −1)
// (R the camera's rotation, X and Y its NDC), so ∂d/∂x = R·(2·tan·aspect/W, 0, 0) and
// ∂d/∂y = R·(0, −2·tan/H, 0); orthographic: the origin moves, ∂o/∂x = R·(height·aspect/W, 0, 0),
// ∂o/∂y = R·(0, −height/H, 0), along the fixed forward direction.
struct CameraDifferentials {
  bool orthographic = false;
  Vec3 eye{0.0f};
  Vec3 forward{0.0f, 0.0f, -1.0f};
  Vec3 dx{0.0f}, dy{0.0f};  // ∂d/∂x, ∂d/∂y (perspective) or ∂o/∂x, ∂o/∂y (orthographic)
};
CameraDifferentials camera_differentials(const Camera& camera, int width, int height);

// The texture footprint ∂uv/∂x, ∂uv/∂y at point p of triangle t seen by a primary ray. The hit moves on
// the triangle's plane (normal n) as the pixel moves (Igehy 1999, eq. for a transfer to a plane):
//   perspective  ∂P/∂x = τ·(∂d/∂x − (∂d/∂x·n)/(d·n)·d),  d = (P − eye)/τ, τ = (P − eye)·forward
//   orthographic ∂P/∂x = ∂o/∂x − (∂o/∂x·n)/(f·n)·f
// and the uvs follow through the barycentrics, ∂b1 = ∂P·(e2 × n)/|n|², ∂b2 = ∂P·(n × e1)/|n|²,
// ∂uv = ∂b1·(uv1 − uv0) + ∂b2·(uv2 − uv0) — the same exact derivative the rasterizer takes at a pixel centre.
TextureFootprint hit_footprint(const CameraDifferentials& camera, const WorldGeometry& world, std::size_t t, Vec3 p);

// `lights` with the diffuse and specular of every light whose entry in `visibility` (light_visibility) is 0
// set to zero, written into `out` (same size): the lights as a shadowed point sees them. Ambient stays.
void mask_lights(std::span<const ShadingLight> lights, std::span<const float> visibility,
                 std::span<ShadingLight> out);

}  // namespace shadelab
