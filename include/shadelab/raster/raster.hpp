// shadelab/raster/raster.hpp — the rasterizer back end as the render module calls it.
//
// render_raster() picks a built-in shader (shaders.hpp) and draws every object with the pipeline
// (pipeline.hpp); a program with its own shaders calls draw() from pipeline.hpp directly.
#pragma once

#include <span>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/raster/shadow_map.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/shading/texture.hpp"

namespace shadelab {

struct FragmentRecord;  // probe.hpp

// Renders `scene` with the built-in shaders for settings.lighting and settings.shading; with
// settings.shadows, with shadow maps of the sizes in `shadow_options` (shadow_map.hpp).
// The scene's textures are loaded first (load_textures: a bad file throws InputError before any pixel);
// objects with maps or vertex colours are drawn with the textured shaders (textured_shaders.hpp).
Image render_raster(const Scene& scene, const RenderSettings& settings, const ShadowMapOptions& shadow_options = {});
// The same with textures already loaded (a filter other than trilinear, a model's embedded images).
Image render_raster(const Scene& scene, const RenderSettings& settings, const TextureSet& textures,
                    const ShadowMapOptions& shadow_options = {});
// The same with the shadow maps already built (build_scene_shadow_maps of this scene's geometry and
// lights; the camera and materials may have changed since). `maps` is read only with settings.shadows,
// and must then be given.
Image render_raster(const Scene& scene, const RenderSettings& settings, const TextureSet& textures,
                    const ShadowMaps* maps);

// What the fragment stage saw at each of `pixels` in render_raster(scene, settings, textures, maps): the
// same draws, each shader wrapped in a ProbeShader (probe.hpp). One record per pixel, in order.
std::vector<FragmentRecord> probe_raster(const Scene& scene, const RenderSettings& settings, const TextureSet& textures,
                                         const ShadowMaps* maps, std::span<const PixelCoord> pixels);

// The maps of every enabled light of `scene` (shadow_map.hpp) after checking each object's mesh:
// they depend on the geometry and the lights, not on the camera, the materials or the picture's size.
ShadowMaps build_scene_shadow_maps(const Scene& scene, int threads, const ShadowMapOptions& shadow_options = {});

}  // namespace shadelab
