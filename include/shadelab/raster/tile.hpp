// shadelab/raster/tile.hpp — per-tile rasterization: coverage, depth test, fragment stage.
//
// Owns: the per-pixel loop. It reads only a TriangleSetup and writes only the pixels of one tile, so
// tiles run in parallel without locks. Coverage is exact integer arithmetic on the edge functions; depth
// is linear in screen space (GL_LESS against a buffer cleared to 1); every other varying is perspective-
// correct: v = (v/w)(x, y) / (1/w)(x, y).
#pragma once

#include <cstdint>

#include "shadelab/raster/setup.hpp"
#include "shadelab/raster/shader.hpp"
#include "shadelab/raster/target.hpp"

namespace shadelab {

// A shader that shades a triangle's visible fragments in one tile together (PhongShader, in SIMD): a
// `fragment_batch(batch, front_facing)` member, or with a per-primitive stage
// `fragment_batch(batch, front_facing, const P& primitive)` (ShadowedPhongShader).
template <class S>
concept BatchFragmentShader =
    ShaderTraits<S>::writes_colour &&
    ((!ShaderTraits<S>::has_primitive_stage &&
      requires(const S& s, FragmentBatch<ShaderTraits<S>::varyings>& b) { s.fragment_batch(b, true); }) ||
     (ShaderTraits<S>::has_primitive_stage &&
      requires(const S& s, FragmentBatch<ShaderTraits<S>::varyings>& b, const typename ShaderTraits<S>::PrimitiveData& p) {
        s.fragment_batch(b, true, p);
      }));

// The fragment stage at pixel (x, y) of a covered triangle: interpolate, then call the shader.
// Varying i at pixel (x, y): (v/w)(x, y) / (1/w)(x, y) for the smooth ones, the provoking vertex's for the flat.
template <RasterShader S, class Store>
inline void interpolate_varyings(const TriangleSetup<S>& tri, int x, int y, Store&& store) {
  using Traits = ShaderTraits<S>;
  const float fx = static_cast<float>(x), fy = static_cast<float>(y);
  const float w = 1.0f / (tri.inv_w.a * fx + tri.inv_w.b * fy + tri.inv_w.c);
  for (int i = 0; i < Traits::smooth; ++i) {
    const PlaneEquation& p = tri.varyings_over_w[static_cast<std::size_t>(i)];
    store(i, (p.a * fx + p.b * fy + p.c) * w);
  }
  for (int i = 0; i < Traits::flat; ++i) store(Traits::smooth + i, tri.flat_varyings[static_cast<std::size_t>(i)]);
}

template <RasterShader S>
inline Vec3 fragment_stage(const S& shader, const TriangleSetup<S>& tri, int x, int y) {
  using Traits = ShaderTraits<S>;
  Varyings<Traits::varyings> in;
  interpolate_varyings(tri, x, y, [&](int i, float v) { in[i] = v; });
  const FragmentContext context{tri.front_facing, x, y, tri.primitive_id};
  if constexpr (Traits::has_primitive_stage) return shader.fragment(in, context, tri.primitive);
  else return shader.fragment(in, context);
}

// Rasterizes `tri` inside `tile`: every pixel whose centre passes the three edge tests (top-left rule)
// and the depth test gets the fragment's colour and depth.
template <RasterShader S>
void rasterize_in_tile(const S& shader, const TriangleSetup<S>& tri, const PixelRect& tile, RenderTarget& target,
                       bool depth_test) {
  const PixelRect r = intersect(tri.bounds, tile);
  if (r.empty()) return;
  const std::size_t stride = static_cast<std::size_t>(target.width());
  if constexpr (BatchFragmentShader<S>) {
    // Visibility first (coverage and depth), then the visible fragments shaded together, in SIMD.
    thread_local FragmentBatch<ShaderTraits<S>::varyings> batch;
    batch.reserve(static_cast<std::size_t>(r.max_x - r.min_x + 1) * static_cast<std::size_t>(r.max_y - r.min_y + 1));
    batch.count = 0;
    for_each_covered_centre(tri.edges, r, [&](int x, int y) {
      const std::size_t i = static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(x);
      const float z = tri.z.a * static_cast<float>(x) + (tri.z.b * static_cast<float>(y) + tri.z.c);
      if (depth_test) {
        if (!(z < target.depth[i])) return false;
        target.depth[i] = z;
      }
      const std::size_t k = batch.count++;
      batch.pixel[k] = i;
      interpolate_varyings(tri, x, y, [&](int v, float value) { batch.varying[static_cast<std::size_t>(v)][k] = value; });
      return false;
    });
    if (batch.count == 0) return;
    if constexpr (ShaderTraits<S>::has_primitive_stage) shader.fragment_batch(batch, tri.front_facing, tri.primitive);
    else shader.fragment_batch(batch, tri.front_facing);
    for (std::size_t k = 0; k < batch.count; ++k) target.colour.pixels[batch.pixel[k]] = Vec3(batch.r[k], batch.g[k], batch.b[k]);
    return;
  }
  for_each_covered_centre(tri.edges, r, [&](int x, int y) {
    const std::size_t i = static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(x);
    const float z = tri.z.a * static_cast<float>(x) + (tri.z.b * static_cast<float>(y) + tri.z.c);
    if constexpr (!ShaderTraits<S>::writes_colour) {  // a depth pass: no fragment, no colour
      if (z < target.depth[i]) target.depth[i] = z;
    } else if (!depth_test) {
      target.colour.pixels[i] = fragment_stage(shader, tri, x, y);
    } else if (z < target.depth[i]) {  // early depth test: fragments never change depth
      target.depth[i] = z;
      target.colour.pixels[i] = fragment_stage(shader, tri, x, y);
    }
    return false;  // every covered pixel
  });
}

}  // namespace shadelab
