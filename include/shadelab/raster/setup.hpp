// shadelab/raster/setup.hpp — perspective divide, viewport, snapping and triangle setup.
//
// Owns: the window-coordinate conventions and TriangleSetup, the one record the rasterizer consumes:
// three integer edge functions (with the top-left fill rule folded in), the screen bounds, and one plane
// equation per interpolated quantity (z, 1/w, and v/w per smooth varying). Everything the per-pixel loop
// needs is computed here, once per triangle.
//
// Conventions (OpenGL's, with row 0 at the top of the image):
//   x_win = (x_ndc + 1)/2 · W,   y_win = (1 − y_ndc)/2 · H,   z_win = (z_ndc + 1)/2 ∈ [0, 1],
//   pixel (x, y) is sampled at (x + ½, y + ½). Vertices are snapped to 1/256 pixel.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "shadelab/core/math.hpp"
#include "shadelab/raster/clip.hpp"
#include "shadelab/raster/shader.hpp"
#include "shadelab/raster/target.hpp"

namespace shadelab {

struct Viewport {
  int width = 0;
  int height = 0;
};

// (x/w, y/w, z/w) with 1/w kept: every varying but depth is interpolated as v/w and 1/w.
struct NdcVertex {
  double x = 0.0, y = 0.0, z = 0.0;
  double inv_w = 1.0;
};

inline NdcVertex perspective_divide(Vec4 clip) {
  const double inv_w = 1.0 / static_cast<double>(clip.w);
  return NdcVertex{clip.x * inv_w, clip.y * inv_w, clip.z * inv_w, inv_w};
}

struct WindowVertex {
  double x = 0.0, y = 0.0;  // pixels, y down
  double z = 0.0;           // window depth in [0, 1]
  double inv_w = 1.0;
};

// x_win = (x_ndc + 1)/2 · W, y_win = (1 − y_ndc)/2 · H, z_win = (z_ndc + 1)/2.
inline WindowVertex viewport_transform(const Viewport& viewport, const NdcVertex& v) {
  return WindowVertex{(v.x + 1.0) * 0.5 * viewport.width, (1.0 - v.y) * 0.5 * viewport.height, (v.z + 1.0) * 0.5,
                      v.inv_w};
}

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelScale = std::int64_t{1} << kSubpixelBits;
// Snapped coordinates stay below 2^29 in magnitude (the guard band keeps them near 2^26 at 16k pixels),
// so products of two edge deltas stay far below 2^63.
inline constexpr std::int64_t kMaxSnapped = std::int64_t{1} << 29;

// E(px, py) = c + px·step_x + py·step_y at the centre of pixel (px, py); the pixel is inside the edge
// when E ≥ 0 (the top-left rule is folded into c as a bias of −1 on edges that are not top or left).
struct EdgeFunction {
  std::int64_t c = 0;
  std::int64_t step_x = 0;
  std::int64_t step_y = 0;
};

// f(px, py) = a·px + b·py + c: a quantity linear in screen space, at the centre of pixel (px, py).
struct PlaneEquation {
  float a = 0.0f, b = 0.0f, c = 0.0f;
};

template <RasterShader S>
struct TriangleSetup {
  using Traits = ShaderTraits<S>;
  std::array<EdgeFunction, 3> edges;
  PixelRect bounds;     // the pixels whose centres may be inside, within the viewport
  PlaneEquation z;      // window depth: linear in screen space, as OpenGL
  PlaneEquation inv_w;  // 1/w
  std::array<PlaneEquation, Traits::smooth> varyings_over_w;  // v/w for each smooth varying
  std::array<float, Traits::flat> flat_varyings;              // from the provoking vertex
  bool front_facing = true;
  std::uint32_t primitive_id = 0;
  [[no_unique_address]] typename Traits::PrimitiveData primitive;
};

// What every piece of one clipped triangle shares: its facing, id, flat varyings, per-primitive data.
template <RasterShader S>
struct TriangleConstants {
  using Traits = ShaderTraits<S>;
  bool front_facing = true;
  std::uint32_t primitive_id = 0;
  std::array<float, Traits::flat> flat_varyings{};
  [[no_unique_address]] typename Traits::PrimitiveData primitive{};
};

// Calls covered(x, y) for every pixel centre of `r` that passes the three edge tests (all three edge
// functions non-negative: the top-left rule is folded into their constants), row by row; stops, and
// returns true, as soon as `covered` returns true. The one walk that both setup's coverage check and
// the tile loop (tile.hpp) use, so the two can never disagree about a pixel.
template <class Covered>
inline bool for_each_covered_centre(const std::array<EdgeFunction, 3>& edges, const PixelRect& r, Covered&& covered) {
  const EdgeFunction& e0 = edges[0];
  const EdgeFunction& e1 = edges[1];
  const EdgeFunction& e2 = edges[2];
  std::int64_t row0 = e0.c + r.min_x * e0.step_x + r.min_y * e0.step_y;
  std::int64_t row1 = e1.c + r.min_x * e1.step_x + r.min_y * e1.step_y;
  std::int64_t row2 = e2.c + r.min_x * e2.step_x + r.min_y * e2.step_y;
  for (int y = r.min_y; y <= r.max_y; ++y) {
    std::int64_t w0 = row0, w1 = row1, w2 = row2;
    for (int x = r.min_x; x <= r.max_x; ++x) {
      if ((w0 | w1 | w2) >= 0 && covered(x, y)) return true;  // sign bits clear: inside all three
      w0 += e0.step_x;
      w1 += e1.step_x;
      w2 += e2.step_x;
    }
    row0 += e0.step_y;
    row1 += e1.step_y;
    row2 += e2.step_y;
  }
  return false;
}

namespace detail {

inline std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
inline std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

// Rounds to the nearest 1/256 pixel, ties to even, as std::nearbyint does in the default rounding mode —
// but inline: clamped first (the limit is an integer, so clamping commutes with rounding), then rounded
// by adding and subtracting 1.5·2^52, which leaves no fraction bits in the sum.
inline std::int64_t snap(double v) {
  const double limit = static_cast<double>(kMaxSnapped);
  double scaled = v * static_cast<double>(kSubpixelScale);
  scaled = scaled < -limit ? -limit : (scaled > limit ? limit : scaled);
  constexpr double kRound = 6755399441055744.0;  // 1.5·2^52
  return static_cast<std::int64_t>((scaled + kRound) - kRound);
}

// The plane through (x_i, y_i, f_i), evaluated at pixel centres: f = f0 + a(x − x0) + b(y − y0) with
// a = (Δf1·Δy2 − Δf2·Δy1)/A, b = (Δf2·Δx1 − Δf1·Δx2)/A, A = Δx1·Δy2 − Δx2·Δy1.
// `inv_area` is 1/A, shared by every plane of the triangle (one division, not two per plane).
inline PlaneEquation plane_through(const std::array<double, 3>& x, const std::array<double, 3>& y, double inv_area,
                                   double f0, double f1, double f2) {
  const double df1 = f1 - f0, df2 = f2 - f0;
  const double a = (df1 * (y[2] - y[0]) - df2 * (y[1] - y[0])) * inv_area;
  const double b = (df2 * (x[1] - x[0]) - df1 * (x[2] - x[0])) * inv_area;
  const double c = f0 + a * (0.5 - x[0]) + b * (0.5 - y[0]);
  return PlaneEquation{static_cast<float>(a), static_cast<float>(b), static_cast<float>(c)};
}

// A triangle whose bounds hold at most this many pixel centres has them tested during setup.
inline constexpr std::int64_t kSmallTrianglePixels = 16;

inline std::int64_t bounds_pixel_count(const PixelRect& r) {
  return (static_cast<std::int64_t>(r.max_x) - r.min_x + 1) * (static_cast<std::int64_t>(r.max_y) - r.min_y + 1);
}

// Whether any pixel centre in (non-empty) `r` is covered.
inline bool covers_any_centre(const std::array<EdgeFunction, 3>& edges, const PixelRect& r) {
  return for_each_covered_centre(edges, r, [](int, int) { return true; });
}

}  // namespace detail

// Snaps a (clipped) triangle to fixed point and computes its edge functions and planes into `setup`
// (written in place: the caller's storage, no copy of the record). Returns false, `setup` half written,
// for a triangle that covers no pixel centre's neighbourhood: zero snapped area, a snapped winding that
// contradicts the triangle's facing (a sliver flipped by snapping), bounds outside the viewport, or — for
// a small triangle, whose few centres are tested here — no pixel centre inside at all.
template <RasterShader S>
bool setup_triangle(const Viewport& viewport, std::array<WindowVertex, 3> window,
                    std::array<const ClipVertex<S::varying_count>*, 3> clip, const TriangleConstants<S>& constants,
                    TriangleSetup<S>& setup) {
  for (const WindowVertex& v : window)
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;

  // Snap, then orient: with y down a front face (counter-clockwise in NDC) has negative area; swapping
  // two vertices makes every triangle's inside the positive side of its three edges.
  std::array<std::int64_t, 3> sx{}, sy{};
  for (int i = 0; i < 3; ++i) {
    sx[i] = detail::snap(window[i].x);
    sy[i] = detail::snap(window[i].y);
  }
  std::int64_t area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
  if (area == 0 || (area < 0) != constants.front_facing) return false;
  if (area < 0) {
    std::swap(sx[1], sx[2]);
    std::swap(sy[1], sy[2]);
    std::swap(window[1], window[2]);
    std::swap(clip[1], clip[2]);
    area = -area;
  }

  // Bounds: pixels px with px·256 + 128 between the extreme snapped coordinates, inside the viewport.
  const std::int64_t half = kSubpixelScale / 2;
  const auto [min_x, max_x] = std::minmax({sx[0], sx[1], sx[2]});
  const auto [min_y, max_y] = std::minmax({sy[0], sy[1], sy[2]});
  const PixelRect bounds = intersect(
      PixelRect{static_cast<int>(std::max<std::int64_t>(detail::ceil_div(min_x - half, kSubpixelScale), -1)),
                static_cast<int>(std::max<std::int64_t>(detail::ceil_div(min_y - half, kSubpixelScale), -1)),
                static_cast<int>(std::min<std::int64_t>(detail::floor_div(max_x - half, kSubpixelScale), viewport.width)),
                static_cast<int>(std::min<std::int64_t>(detail::floor_div(max_y - half, kSubpixelScale), viewport.height))},
      PixelRect{0, 0, viewport.width - 1, viewport.height - 1});
  if (bounds.empty()) return false;

  // Edge k runs from vertex k+1 to vertex k+2: E(P) = Δx·(P_y − Y_a) − Δy·(P_x − X_a), positive inside.
  // Top-left rule (y down, inside on the right of the edge's direction): a left edge goes up (Δy < 0), a
  // top edge is horizontal going right (Δy = 0, Δx > 0). Pixel centres exactly on other edges are out.
  std::array<EdgeFunction, 3> edges;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const std::int64_t dx = sx[b] - sx[a], dy = sy[b] - sy[a];
    const bool top_left = dy < 0 || (dy == 0 && dx > 0);
    EdgeFunction& e = edges[k];
    e.c = dx * (half - sy[a]) - dy * (half - sx[a]) - (top_left ? 0 : 1);
    e.step_x = -dy * kSubpixelScale;
    e.step_y = dx * kSubpixelScale;
  }

  // A small triangle (most of a dense mesh's) often covers no pixel centre at all: test its few centres
  // now, with exactly the arithmetic of the per-pixel loop, and drop it before any plane is computed.
  if (detail::bounds_pixel_count(bounds) <= detail::kSmallTrianglePixels && !detail::covers_any_centre(edges, bounds))
    return false;
  setup.bounds = bounds;
  setup.edges = edges;

  // Planes through the exact (unsnapped) window positions: snapping moves a vertex by up to 1/512 pixel,
  // which would shift every interpolated value (a world position by ~1e-4 of a pixel's footprint); the
  // exact planes put each pixel's values where the ray through its centre meets the triangle. Only a
  // sliver whose exact area is far below its snapped one (snapping fattened it) keeps the snapped planes,
  // so the gradients stay bounded.
  const double scale = static_cast<double>(kSubpixelScale);
  const double snapped_area = static_cast<double>(area) / (scale * scale);
  std::array<double, 3> x{window[0].x, window[1].x, window[2].x};
  std::array<double, 3> y{window[0].y, window[1].y, window[2].y};
  double area_pixels = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (!(area_pixels > 0.5 * snapped_area)) {
    x = {sx[0] / scale, sx[1] / scale, sx[2] / scale};
    y = {sy[0] / scale, sy[1] / scale, sy[2] / scale};
    area_pixels = snapped_area;
  }
  const double inv_area = 1.0 / area_pixels;
  setup.z = detail::plane_through(x, y, inv_area, window[0].z, window[1].z, window[2].z);
  setup.inv_w = detail::plane_through(x, y, inv_area, window[0].inv_w, window[1].inv_w, window[2].inv_w);
  for (int i = 0; i < ShaderTraits<S>::smooth; ++i) {
    setup.varyings_over_w[static_cast<std::size_t>(i)] =
        detail::plane_through(x, y, inv_area, clip[0]->varyings[i] * window[0].inv_w,
                              clip[1]->varyings[i] * window[1].inv_w, clip[2]->varyings[i] * window[2].inv_w);
  }
  setup.flat_varyings = constants.flat_varyings;
  setup.front_facing = constants.front_facing;
  setup.primitive_id = constants.primitive_id;
  setup.primitive = constants.primitive;
  return true;
}

}  // namespace shadelab
