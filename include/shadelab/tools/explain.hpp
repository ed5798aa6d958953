// shadelab/tools/explain.hpp — explain a pixel: every number between the scene and its 8-bit value.
//
// Owns: `shadelab explain`'s account of one pixel of render(scene, settings): what the pixel sees (object,
// mesh, triangle, material, point, normals), where its colour was lit (the pixel, the three vertices, the
// centroid or the provoking vertex) and, there, each term of the lighting sum (shading/breakdown.hpp), then
// the way out: exposure, the sRGB curve and the 8-bit rounding.
//
// Nothing is rendered a second way. The raster back end's fragment inputs are captured through its own
// pipeline (raster/probe.hpp), the ray back end's hit through its own trace (probe_ray), and `radiance` is
// the value the render wrote there; `explained` is what the breakdown's terms add up to, which equals it
// within float rounding (the rasterizer's SIMD shading and plane interpolation: about 1e-6 relative).
// Limits, each refused with an InputError: the path tracer (a Monte Carlo average has no single sum to
// show) and anti-aliasing (samples > 1: a pixel is then the average of several sums).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/shading/breakdown.hpp"

namespace shadelab {

// Where the pixel's colour was lit (shading model × lighting model).
enum class LitWhere {
  pixel,            // Phong shading: at the point the pixel sees
  vertices,         // Gouraud: at the three vertices, the colours interpolated
  centroid,         // flat (lambert, phong, blinn-phong): at the triangle's centroid, with its face normal
  provoking_vertex  // flat with gl or none: at the provoking (last) vertex, as OpenGL
};

// One vertex of the triangle, lit (Gouraud, gl flat).
struct VertexExplanation {
  std::uint32_t index = 0;        // in the mesh
  Vec3 position{0.0f};            // world
  Vec3 normal{0.0f};              // world, unit
  float weight = 0.0f;            // its share of the pixel: the perspective-correct barycentric (1 for gl flat)
  ShadingBreakdown lighting;      // the vertex colour, term by term
  Vec3 colour{0.0f};              // the vertex colour the pixel interpolates: the render's evaluation of these
                                  // inputs (the rasterizer's SIMD shade_batch, or lighting.colour where it is scalar)
  std::optional<Vec3> rendered;   // raster: the colour the vertex stage itself computed, for comparison
};

struct PixelExplanation {
  PixelCoord pixel;
  int width = 0, height = 0;
  Backend backend = Backend::raster;
  LightingModel lighting = LightingModel::blinn_phong;
  ShadingModel shading = ShadingModel::phong;
  bool hit = false;  // false: the background (radiance = settings.background)

  // What the pixel sees.
  std::size_t object = 0, mesh = 0, triangle = 0;  // triangle: index in the mesh
  std::string material;
  bool front_facing = true;
  bool back_material = false;   // lit with the material's back side (two-sided lighting of a back face)
  Vec3 position{0.0f};          // the world point the pixel sees (raster: interpolated; ray: the hit)
  Vec3 geometric_normal{0.0f};  // unit (p1 − p0) × (p2 − p0) of the world triangle
  std::optional<Vec3> interpolated_normal;  // Phong: the interpolated vertex normal before renormalising
  bool textured = false;        // maps or vertex colours (broken down under Phong shading only; else see `notes`)
  std::optional<Vec3> mapped_normal;  // textured Phong: the lit side's normal after the normal and bump maps

  LitWhere lit_where = LitWhere::pixel;
  std::optional<ShadingBreakdown> at_point;   // pixel and centroid: the sum, term by term
  std::vector<VertexExplanation> vertices;    // vertices: all three; provoking vertex: that one
  std::vector<float> visibility;              // with shadows: per light at the pixel (1 lit, 0 shadowed)

  // What the explanation adds up to: the lit point's sum (at_point->colour), or Σ weight·vertex colour — each
  // evaluated as the render evaluates it: where the rasterizer shades in SIMD (Phong shading, Gouraud
  // vertices), shade_batch() of the same inputs, which the scalar breakdown matches within about 1e-6.
  Vec3 explained{0.0f};
  Vec3 radiance{0.0f};   // the value the render wrote at the pixel (linear, before exposure)
  float exposure = 0.0f;  // EV; the gain is 2^exposure
  Vec3 linear{0.0f};      // radiance·2^EV: the .pfm / .exr value
  bool srgb = true;       // the 8-bit formats' encoding: the sRGB curve (default) or linear
  Vec3 encoded{0.0f};     // linear through the sRGB curve (or as is), before clamping and rounding
  std::array<std::uint8_t, 3> srgb8{};  // round(255·clamp(encoded, 0, 1)): the .png value
  std::vector<std::string> notes;       // what the numbers above leave out
};

// Explains `pixels` of render(scene, settings) with one preparation and one probed frame. Throws
// InputError for settings render() refuses, the path back end, samples > 1, and a pixel outside the image.
std::vector<PixelExplanation> explain_pixels(const Scene& scene, const RenderSettings& settings,
                                             std::span<const PixelCoord> pixels);
PixelExplanation explain_pixel(const Scene& scene, const RenderSettings& settings, PixelCoord pixel);

// The explanation as a student reads it: each number with the formula it comes from.
std::string explanation_text(const PixelExplanation& e, const Scene& scene);

// Names for the text and the JSON.
std::string_view to_string(LitWhere where);

}  // namespace shadelab
