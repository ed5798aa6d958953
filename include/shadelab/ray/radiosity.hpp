// shadelab/ray/radiosity.hpp — progressive-refinement radiosity (`--backend radiosity`).
//
// Owns: cutting the scene's triangles into patches, shooting light between them (Cohen, Chen, Wallace,
// Greenberg 1988, "A progressive refinement approach to fast radiosity image generation"), and the
// solution as a mesh of vertex colours that any camera can rasterise. Must not touch: the rasterizer (the
// render module draws the solution), the local lighting models (it is held against the path tracer).
//
// Radiometry, stated once (the path tracer's units, path_tracer.hpp, so the two agree):
//  * Every surface is Lambertian: radiosity B (exitance, W/m²) and radiance L = B/π leave the front
//    (counter-clockwise) side of a patch; a patch receives light on its front side only. ρ is the front
//    material's diffuse reflectance (times the mean vertex colour; texture maps are not read), clamped
//    to [0, 1]; an emitter of radiance Le starts with B = E = π·Le, unshot. Specular and ambient terms
//    are not used (the ambient term is what the solution computes).
//  * The lights (lights_for_global_illumination: the enabled ones that are no area proxy) shoot first,
//    as point sources, each once: a patch at centroid x facing the light receives the irradiance
//    E = π·d_l·att·spot·max(N·L, 0) (ShadingLight's colour units, as the path tracer's next-event
//    estimation), where the shadow ray from x reaches the light, and keeps ρ·E as unshot radiosity.
//  * Then, as long as unshot power is left: the patch i of most unshot power ΔB_i·A_i (summed over the
//    channels) shoots it to every other patch j, ΔB_j += ρ_j·ΔB_i·F_ji, with the form factor from the
//    receiver's centroid (a differential area) to the shooter, by the disc approximation of Wallace,
//    Elmquist, Haines 1989, "A ray tracing algorithm for progressive radiosity":
//        F_ji ≈ V_ij · A_i·cosθ_i·cosθ_j / (π·r² + A_i)
//    with V_ij the visibility of the centroids (one ray through the scene's accelerator). It is exact for
//    a disc seen face-on along its axis (R²/(h² + R²)) and stays below 1 as r → 0. A shooter closer than
//    two of its own sizes to the receiver is cut into its four midpoint triangles, each shot on its own.
//  * The solution stops when the unshot power is below settings.radiosity_threshold of all the power
//    brought into the scene (the emitters' plus what the lights delivered), or after 50 shots per patch.
//  * Patches: each triangle is cut at its edges' midpoints into four, again and again, while its longest
//    edge is longer than the patch size (settings.patch_size; 0: a 16th of the scene's bounding-box
//    diagonal), at most 8 times (65536 patches per triangle) and to 1,000,000 patches in all (a larger
//    scene is refused). Midpoints are shared by the triangles on both sides of an edge where both are
//    cut; where only one is, the vertex is a T-junction (no crack in the geometry, a seam in the colour).
//  * Each vertex's radiance is the area-weighted mean of the patches around it (vertices as the meshes
//    share them: a cube's 24 keep its hard edges), so the rasteriser's interpolation draws it smoothly.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "shadelab/scene/scene.hpp"

namespace shadelab {

struct WorldGeometry;  // ray/world.hpp

// F_ji of the disc approximation (above): a differential receiver at `receiver` facing `receiver_normal`
// and a shooter of area `shooter_area` at `shooter` facing `shooter_normal`, without visibility; 0 where
// either faces away.
float disc_form_factor(Vec3 shooter, Vec3 shooter_normal, float shooter_area, Vec3 receiver, Vec3 receiver_normal);

struct RadiosityReport {
  int shots = 0;                 // patches shot so far (the lights not counted)
  double unshot_fraction = 1.0;  // unshot power / power brought in
};
// Called after every `every` shots and once at the end.
using RadiosityProgress = std::function<void(const RadiosityReport&)>;

struct RadiositySolution {
  // The solution, ready to draw with LightingModel::baked: one world-space mesh of the patches whose vertex
  // colours are the radiance L = B/π, one white material, no lights, the input scene's camera and name.
  Scene baked;
  // Per patch (triangle of baked.meshes[0]): area, radiosity B (emission included) and emitted E.
  std::vector<float> patch_area;
  std::vector<Vec3> patch_radiosity;
  std::vector<Vec3> patch_emission;
  double power_in = 0.0;         // Σ E·A over the emitters + what the lights delivered, over the channels
  RadiosityReport report;
  int light_rays = 0;            // shadow rays of the lights' first shot
  long long form_factor_rays = 0;
  double seconds = 0.0;
};

// Solves the scene (settings: patch_size, radiosity_threshold, threads, accelerator) on the world geometry
// built from it. Throws InputError when the patch size asks for more than the patch budget.
RadiositySolution solve_radiosity(const Scene& scene, const RenderSettings& settings, const WorldGeometry& world,
                                  const RadiosityProgress& progress = {}, int every = 0);
// The same, building the world geometry itself.
RadiositySolution solve_radiosity(const Scene& scene, const RenderSettings& settings,
                                  const RadiosityProgress& progress = {}, int every = 0);

// The patch size solve_radiosity uses for `scene` under `settings`.
float radiosity_patch_size(const Scene& scene, const RenderSettings& settings);

}  // namespace shadelab
