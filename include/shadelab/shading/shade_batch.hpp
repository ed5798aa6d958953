// shadelab/shading/shade_batch.hpp — shade_side() for many points at once, in SIMD.
//
// The same sum as shade_side() (lighting.hpp), term for term, evaluated in float for a whole vector of
// points per instruction (Highway; the widest of AVX-512, AVX2, SSE4 or scalar the CPU has, chosen at
// run time). The inputs are structures of arrays, so that a rasterizer tile or a vertex buffer can be
// shaded without repacking:
//   colour_k = shade_side(context, p_k, n_k', colours, visibility_k),  k = 0 … N−1
// with n_k' = −n_k where context.two_sided and point k is back-facing, n_k elsewhere.
// Every point is lit with the one untextured material side `colours` (a caller with mixed facing shades
// its front and back points in two batches). The specular and spot powers x^n are computed as
// exp(n·log x) with Highway's Exp and Log (x = 0 exactly: 0, or 1 for n = 0); against std::pow the
// colours agree within about 1e-6 relative (tests/shading/shade_batch_test.cpp measures it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "shadelab/shading/lighting.hpp"

namespace shadelab {

// N points, one array per coordinate (all the same length N).
struct PointBatch {
  std::span<const float> px, py, pz;        // world-space positions
  std::span<const float> nx, ny, nz;        // unit shading normals, as the geometry gives them
  std::span<const std::uint8_t> front_facing;  // 1 = front; empty: every point front-facing
};

// N colours, one array per channel (each at least N long).
struct ColourBatch {
  std::span<float> r, g, b;
};

// Shades the N points of `points` into `out`. `visibility`, when not empty, holds lights × N values,
// light-major: visibility[i·N + k] ∈ [0,1] is light i's visibility at point k (as shade_side()'s).
// Throws std::invalid_argument when the arrays' lengths disagree.
void shade_batch(const ShadingContext& context, const PointBatch& points, const SurfaceColours& colours,
                 const ColourBatch& out, std::span<const float> visibility = {});

// The instruction set shade_batch() runs with on this CPU now, e.g. "AVX3", "AVX2", "SSE4", "SCALAR".
const char* shade_batch_target();

}  // namespace shadelab
