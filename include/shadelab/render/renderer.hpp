// shadelab/render/renderer.hpp — a scene prepared once and rendered many times (a lab, a turntable).
//
// The per-scene work, done once and kept until something it depends on changes:
//
//   prepared            built                          depends on                  rebuilt by
//   completed meshes    at construction                meshes, which materials      set_materials, where a
//                       (smooth normals where a mesh   have a normal map            material gains or loses
//                       has none, tangents where a                                  a normal map
//                       normal map needs them)
//   textures            at construction                the materials' maps          set_materials, where a
//                       (load_textures)                                             map changes
//   world geometry      on the first ray or path       the completed meshes and     with the meshes above
//                       frame (build_world_geometry:   the objects
//                       world-space triangles, BVH)
//   shadow maps         on the first raster frame      the geometry and the lights  set_lights
//                       with settings.shadows
//   radiosity solution  on the first radiosity frame   the geometry, the lights,    set_lights, set_materials,
//                       (ray/radiosity.hpp)            the materials, patch_size    a frame with another
//                                                      and radiosity_threshold      patch size or threshold
//
// Nothing prepared depends on the camera or on the render settings (size, samples, back end, lighting
// and shading models, cull, two_sided, threads): set_camera and a frame with new settings rebuild
// nothing (but the radiosity solution for a new patch size). A baked-light frame (LightingModel::baked,
// raster or ray) draws every material white and without maps, so each pixel is its vertex colour. A new mesh or object list is a new Renderer.
//
// Every frame equals render(scene(), settings) byte for byte; render() is this class used once.
// One Renderer is not for several threads at once (a frame uses settings.threads itself).
#pragma once

#include <memory>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/ray/radiosity.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

// How often each piece was built: a frame that changes nothing builds nothing.
struct PreparationCounts {
  int mesh_completions = 0;
  int texture_loads = 0;
  int world_builds = 0;
  int shadow_map_builds = 0;
  int radiosity_solutions = 0;
};

class Renderer {
 public:
  // Checks the objects' indices (InputError) and completes the meshes; loads the textures (InputError
  // for a missing or bad file).
  explicit Renderer(Scene scene);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  const Scene& scene() const;
  void set_camera(const Camera& camera);
  void set_lights(std::vector<Light> lights);
  void set_materials(std::vector<Material> materials);  // as many as the scene has (InputError otherwise)

  // Builds now what a frame with `settings` needs (the world geometry for ray and path, the shadow maps
  // for shadowed raster frames), so that the next frame's time is the frame alone.
  void prepare(const RenderSettings& settings);
  // Solves the radiosity of `settings` now (if not already), calling `progress` every `every` shots.
  const RadiositySolution& solve_radiosity(const RenderSettings& settings, const RadiosityProgress& progress,
                                           int every);
  // One frame, exactly as render(scene(), settings). Throws InputError for bad settings.
  Image render(const RenderSettings& settings);

  const PreparationCounts& preparation_counts() const;

 private:
  // render()'s: the frame draws `scene` itself, copied only where a mesh needs completing or an edit comes.
  explicit Renderer(const Scene* scene);
  friend Image render(const Scene& scene, const RenderSettings& settings);

  struct Prepared;
  std::unique_ptr<Prepared> p_;
};

}  // namespace shadelab
