// shadelab/tools/terms.hpp — per-term images (AOVs): the beauty image taken apart into its lighting
// terms, and the geometry each pixel saw (normal, depth, uv).
//
// The lighting terms need no change to the shaders. The one sum every model evaluates (lighting.hpp),
//   L = Le + ρa·A + Σ att·spot·(ρa·a_l + ρd·max(N·L,0)·d_l + f·ρs·S·s_l),
// is linear in each material colour apart, so each term is a render of the scene edited until only it
// survives:
//   emission   Le                                  every colour but Le zeroed
//   ambient    ρa·A + Σ att·spot·ρa·a_l            every colour but ρa zeroed (a gl light's a_l counts here)
//   diffuse    Σ att·spot·ρd·max(N·L,0)·d_l        every colour but ρd zeroed
//   specular   Σ att·spot·f·ρs·S·s_l               every colour but ρs zeroed
//   lightK     att·spot·(ρa·a_l + ρd·… + f·ρs·…)   light K alone, Le and the global ambient A zeroed
// so emission + ambient + diffuse + specular = beauty, and the lights plus emission plus ρa·A (the
// ambient image where no light has an ambient colour) = beauty, pixel for pixel, for flat, Gouraud and
// Phong shading (interpolation and the anti-aliasing box filter are linear too). The background is in
// none of them (black).
//
// The clamping models (gl, none) clamp each lit colour to [0,1]. Their terms are taken *before* the
// clamp: each edited render has its material colours scaled by 2^-16 (exact in floating point) so that
// no clamp bites, and is scaled back. Then clamp(Σ terms) = beauty where the clamp is per pixel (Phong
// shading, the ray caster, flat); under Gouraud OpenGL clamps each vertex before interpolating, so there
// beauty ≤ clamp(Σ terms), equal inside triangles with no clamped vertex. Under `none` (unlit) the
// picture is ρd alone: `diffuse` is it and every other term, each light's included, is black.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

enum class TermKind { ambient, diffuse, specular, emission, light, normal, depth, uv };

struct TermRequest {
  TermKind kind = TermKind::diffuse;
  int light = -1;  // TermKind::light: the light's index in Scene::lights (the scene file's lights[K])
  bool operator==(const TermRequest&) const = default;
};

// "ambient", "diffuse", ..., "light2", "normal", "depth", "uv".
std::string term_name(const TermRequest& term);
// normal, depth and uv: data, written as is (no exposure, no sRGB curve).
bool is_geometry_term(TermKind kind);

// Every term of `scene`: the four lighting terms, one per light, then normal, depth and uv.
std::vector<TermRequest> all_terms(const Scene& scene);

// The --aov list: names separated by commas, from ambient, diffuse, specular, emission, normal, depth,
// uv, lights=K (light K; the whole numbers that follow it are more lights: lights=0,2) and lights (every
// light). Throws InputError naming --aov for an unknown name or a light the scene does not have.
std::vector<TermRequest> parse_term_list(std::string_view text, const Scene& scene);

// The scene's materials with every colour but the one `term` keeps set to zero, front and back (and the
// kept one times `scale`): ambient keeps ρa, diffuse ρd, specular ρs, emission Le, a light all but Le.
std::vector<Material> materials_keeping(const std::vector<Material>& materials, TermKind term, float scale = 1.0f);

struct TermImage {
  std::string name;  // term_name()
  Image image;       // linear; normal as n·0.5 + 0.5, depth normalised to [0,1], uv as (u, v, 0)
  bool geometry = false;
  std::string note;  // depth: what 0 and 1 stand for, in scene units
};

// Renders each term in `which` with `settings` (back end raster or ray; the geometry terms at one sample
// per pixel centre). Throws InputError for the path tracer (its picture is not a sum of local terms) and
// for a light index out of range.
std::vector<TermImage> render_terms(const Scene& scene, const RenderSettings& settings,
                                    std::span<const TermRequest> which);

// What the camera ray through each pixel centre hits, by the back end `settings` names (raster: a user
// shader pair in the programmable pipeline; ray: the ray caster's hits). `scene` must have its normals
// (Renderer::scene() has). Pixels that see nothing: normal and uv 0, depth +infinity.
struct GeometryBuffers {
  int width = 0, height = 0;
  Image normal;  // world space, unit, as lighting sees it: the facet's under flat shading (the provoking
                 // vertex's under gl / none), the interpolated one otherwise; flipped on back faces with two_sided
  Image uv;      // (u, v, 0)
  std::vector<float> depth;  // eye-space depth along the view direction, (P − eye)·forward
};
GeometryBuffers render_geometry_buffers(const Scene& scene, const RenderSettings& settings);

// Depth normalised for viewing: (d − nearest)/(farthest − nearest) over the pixels that see the scene
// (0 where all are equal), 1 on the background, as OpenGL clears its depth buffer. Writes the range.
Image normalised_depth(const GeometryBuffers& buffers, float& nearest, float& farthest);

}  // namespace shadelab
