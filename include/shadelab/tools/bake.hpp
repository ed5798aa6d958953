// shadelab/tools/bake.hpp — `shadelab bake`: the view-independent light of a scene, stored at its vertices.
//
// Owns: evaluating the diffuse, view-independent part of the scene's lighting model at every vertex, cutting
// triangles where that light is not linear enough to interpolate, and writing the result as a PLY or GLB
// file of vertex colours that `--lighting baked` draws unlit. Must not touch: the lighting models themselves
// (it calls shade_side with the specular term removed), the renderers.
//
// The light stored at a vertex (position P, smooth normal N, front material, vertex colour c):
//   L = Le + ρa·c·A + Σ att·spot·(ρa·c·a_l + v_i·ρd·c·max(N·L,0)·d_l)
// — shade_side() of settings.lighting with ρs = 0 (no specular: it depends on the viewer), v_i the shadow
// ray's verdict with `shadows` (ray/visibility.hpp) and 1 without. The gl model keeps its clamp to [0, 1].
// Texture maps are not read. With `indirect`, each final vertex also gets ρd·c·E_ind/π, the path tracer's
// indirect light (path_tracer.hpp, indirect_irradiance_over_pi: settings.max_depth, seed), after the cuts,
// which follow the direct light only (the Monte Carlo noise of the indirect light would cut everywhere).
//
// Refinement: an edge is split at its midpoint M where the light evaluated there differs from the mean of its
// ends by more than `tolerance` in some channel, |L(M) − (L(a) + L(b))/2| > tolerance (linear radiance); a
// triangle with any such edge is cut into its four midpoint triangles, which are tested again, at most
// `max_depth` times, while the mesh stays under `max_triangles`. Midpoints are shared with the neighbour
// across the edge where it is cut too; where it is not, the midpoint is a T-junction (a seam in the colour,
// no crack in the geometry).
#pragma once

#include <cstddef>
#include <string>

#include "shadelab/scene/scene.hpp"

namespace shadelab {

struct BakeOptions {
  bool shadows = false;
  float tolerance = 0.02f;              // linear radiance
  int max_depth = 4;                    // cuts per input triangle (each one makes four)
  std::size_t max_triangles = 2'000'000;
  bool indirect = false;                // add the path tracer's indirect light
  int indirect_samples = 64;            // paths per vertex for it
};

struct BakeResult {
  Mesh mesh;  // world space, with normals and vertex colours (linear radiance)
  std::size_t input_triangles = 0;
  std::size_t triangles_cut = 0;
  std::size_t shadow_rays = 0;
};

// Bakes `scene` lit as `settings` says (lighting model, global ambient, two_sided is not used: the front).
BakeResult bake_lighting(const Scene& scene, const RenderSettings& settings, const BakeOptions& options);

// Writes the baked mesh atomically (temporary file, then rename) as binary PLY or GLB, by the extension.
// PLY: float x y z, nx ny nz and red green blue, sRGB-encoded as the PLY loader expects (values above 1
// kept: the curve extends past 1). GLB: POSITION, NORMAL and COLOR_0 (linear, clamped to [0, 1] as glTF
// asks), uint32 indices, one white material. Throws InputError for another extension or a failed write.
void write_baked_mesh(const std::string& path, const Mesh& mesh);

}  // namespace shadelab
