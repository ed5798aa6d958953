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

// The fragment stage at pixel (x, y) of a covered triangle: interpolate, then call the shader.
template <RasterShader S>
inline Vec3 fragment_stage(const S& shader, const TriangleSetup<S>& tri, int x, int y) {
  using Traits = ShaderTraits<S>;
  const float fx = static_cast<float>(x), fy = static_cast<float>(y);
  const float w = 1.0f / (tri.inv_w.a * fx + tri.inv_w.b * fy + tri.inv_w.c);
  Varyings<Traits::varyings> in;
  for (int i = 0; i < Traits::smooth; ++i) {
    const PlaneEquation& p = tri.varyings_over_w[static_cast<std::size_t>(i)];
    in[i] = (p.a * fx + p.b * fy + p.c) * w;
  }
  for (int i = 0; i < Traits::flat; ++i) in[Traits::smooth + i] = tri.flat_varyings[static_cast<std::size_t>(i)];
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
