// shadelab/ray/path_tracer.hpp — the global-illumination reference (`--backend path`).
//
// Owns: unbiased Monte Carlo path tracing of the scene's lights and emissive surfaces, its BRDF
// (Lambert + normalised Phong lobe), sampling, and progressive output. Must not touch: the local
// lighting models (it is what they are held against), the rasterizer, image encoding.
//
// Radiometry, stated once:
//  * BRDF f = ρd/π + ρs·(n+2)/(2π)·max(cos α, 0)^n, α the angle between ωi and the mirror direction
//    of ωo (Lafortune & Willems 1994's normalised Phong lobe). Energy is conserved by scaling ρd and
//    ρs per channel by 1/(ρd+ρs) where ρd + ρs > 1. ρa (ambient) and the global ambient are not
//    used: the ambient term is what GI computes.
//  * Lights by next-event estimation, using ShadingLight's numbers, which are OpenGL colour units (a
//    light of colour c lights a facing white Lambertian surface to radiance c, i.e. irradiance π·c):
//    L += f·cosθ·π·d_l·att·spot. That is I·cosθ/d² = Φ·cosθ/(4πd²) for a point light (spot: times its
//    cone) and E·cosθ for a directional light; a `gl` light of diffuse colour c gives irradiance
//    π·c·att·spot, so that it lights a diffuse surface exactly as the local models say (its ambient
//    and specular colours are not used).
//  * Emission Le of a material is a one-sided area light, as physical emitters are: it leaves the front
//    (counter-clockwise) side, and the back side only with two_sided, with the back material's Le.
//    (Reflection follows shade()'s rule: a back face reflects with the front material unless two_sided.)
//    Emitters are reached both by BSDF sampling and by next-event estimation over emissive triangles
//    (chosen ∝ area × luminance of Le), combined with the power heuristic (Veach 1995).
//  * Camera rays that miss see settings.background; other rays that escape gather nothing (the
//    background is a backdrop, not a light).
//  * max_depth counts scattering events as pbrt does: 1 = direct lighting only (emission seen by the
//    camera, plus light and emitter NEE at the first hit and emitters found by one BSDF sample).
//  * Russian roulette from the fourth vertex on, survival = min(max β, 0.95), unbiased.
//  * The shading normal is the interpolated one (or the geometric one with flat shading), turned to
//    the side the ray arrives from; a sampled bounce never passes below the geometric surface. Shadow
//    rays of next-event estimation start on the smooth surface of the vertex normals (ray_caster.hpp's
//    ShadowOrigin, Hanika 2021), so a light in the terminator band — behind the facet, in front of the
//    smooth tangent plane — still lights a low-poly model there.
//  * Textures (shading/surface.hpp): ρd is multiplied by the diffuse texel and the vertex colour, and the
//    shading normal is bump- or normal-mapped (under every shading setting: the path tracer shades per
//    hit), before the energy-conserving scale; the mip level comes from the camera ray's differentials at
//    the first hit, level 0 (bilinear) after a bounce. Emission and ρs are not textured.
//  * settings.path_brdf = lecture replaces the reflection of the point-like lights by the local model of
//    settings.lighting, term for term: L += β·shade_side(p, N, ρd, ρs, n) with each light's shadow-ray
//    visibility, no ambient (ρa, the global ambient and the lights' a_l: the light paths stand for it) and
//    no Le (emission is added once, as above). With max_depth 1, Phong shading and ambient 0 that is the
//    ray caster's picture with shadows, pixel for pixel up to the Monte Carlo error of the pixel area;
//    after a bounce the viewer is the path's previous vertex. Emitters and the bounces themselves keep
//    the physical BRDF above (the lecture lobes are not reciprocal and have no sampling density).
//  * settings.lighting (with the physical BRDF), cull and the camera's near/far planes do not apply: the
//    path tracer has its own BRDF and sees every face at any distance; it shades every hit, so Gouraud
//    shading is the interpolated normal's, as Phong, and flat the facet's normal at the hit.
//  * Pixel samples are jittered uniformly inside the pixel (box filter); the random numbers of sample
//    s of pixel p come from a PCG32 stream seeded by (seed, p, s), so the image is the same for any
//    number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

struct WorldGeometry;  // ray/world.hpp

struct PathStats {
  int samples_per_pixel = 0;     // samples done per pixel (fewer than asked if the callback stopped it)
  double seconds = 0.0;          // wall time of the tracing, without the BVH build
  double build_seconds = 0.0;    // BVH and light set-up
  double samples_per_second = 0.0;  // pixel samples (camera paths) per second
  std::uint64_t rays = 0;        // nearest-hit and shadow rays traced
  bool stopped = false;          // the progress callback asked to stop
};

// Called with the average image of the samples so far and how many per pixel that is; return false to
// stop the render there (the image returned is then that average, a valid picture).
using PathProgress = std::function<bool(const Image& average, int samples_done)>;

struct PathProgressOptions {
  int every_samples = 16;      // call after at least this many samples per pixel ...
  double every_seconds = 2.0;  // ... or after this much time, whichever comes first (0 = never by time)
};

struct PathResult {
  Image image;
  PathStats stats;
};

// Path traces settings.samples_per_pixel samples per pixel (seed settings.seed, depth settings.max_depth).
// The callback, if any, is also called once at the end.
PathResult render_path(const Scene& scene, const RenderSettings& settings, const PathProgress& progress = {},
                       PathProgressOptions options = {});
// The same with the world geometry already built (build_world_geometry of this scene's meshes and
// objects); stats.build_seconds then counts the light set-up only.
PathResult render_path(const Scene& scene, const RenderSettings& settings, const WorldGeometry& world,
                       const PathProgress& progress = {}, PathProgressOptions options = {});

// For baking (tools/bake.hpp): the indirect light at points (triangle, barycentrics) of the world geometry,
// on the front (geometric normal) side, as E_ind/π, so that a diffuse surface of ρd reflects L = ρd·E_ind/π:
//   E_ind/π = (1/π)∫ L_r(ω) cosθ dω ≈ (1/N) Σ L_r(ω_i),  ω_i cosine-distributed about the smooth normal
// (pdf cosθ/π), N = samples, L_r the path tracer's radiance along ω_i (settings: max_depth, path_brdf,
// seed) less the emission of the first surface met, which is direct light. A miss gathers nothing.
std::vector<Vec3> indirect_irradiance_over_pi(const Scene& scene, const RenderSettings& settings,
                                              const WorldGeometry& world, std::span<const std::uint32_t> triangles,
                                              std::span<const Vec3> barycentrics, int samples);

}  // namespace shadelab
