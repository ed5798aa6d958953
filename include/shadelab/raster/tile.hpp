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
  const EdgeFunction& e0 = tri.edges[0];
  const EdgeFunction& e1 = tri.edges[1];
  const EdgeFunction& e2 = tri.edges[2];
  std::int64_t row0 = e0.c + r.min_x * e0.step_x + r.min_y * e0.step_y;
  std::int64_t row1 = e1.c + r.min_x * e1.step_x + r.min_y * e1.step_y;
  std::int64_t row2 = e2.c + r.min_x * e2.step_x + r.min_y * e2.step_y;
  const std::size_t stride = static_cast<std::size_t>(target.width());
  for (int y = r.min_y; y <= r.max_y; ++y) {
    std::int64_t w0 = row0, w1 = row1, w2 = row2;
    const float z_row = tri.z.b * static_cast<float>(y) + tri.z.c;
    const std::size_t row_start = static_cast<std::size_t>(y) * stride;
    for (int x = r.min_x; x <= r.max_x; ++x) {
      if ((w0 | w1 | w2) >= 0) {  // all three non-negative: the sign bits are clear
        const std::size_t i = row_start + static_cast<std::size_t>(x);
        const float z = tri.z.a * static_cast<float>(x) + z_row;
        if constexpr (!ShaderTraits<S>::writes_colour) {  // a depth pass: no fragment, no colour
          if (z < target.depth[i]) target.depth[i] = z;
        } else if (!depth_test) {
          target.colour.pixels[i] = fragment_stage(shader, tri, x, y);
        } else if (z < target.depth[i]) {  // early depth test: fragments never change depth
          target.depth[i] = z;
          target.colour.pixels[i] = fragment_stage(shader, tri, x, y);
        }
      }
      w0 += e0.step_x;
      w1 += e1.step_x;
      w2 += e2.step_x;
    }
    row0 += e0.step_y;
    row1 += e1.step_y;
    row2 += e2.step_y;
  }
}

}  // namespace shadelab
