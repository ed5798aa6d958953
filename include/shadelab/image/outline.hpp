// shadelab/image/outline.hpp — silhouette and crease lines from what each pixel centre sees.
//
// Owns: the edge rule and the drawing of the lines. The buffers it reads are filled by the back ends —
// the rasterizer from its depth buffer and a face-normal pass, the ray caster from its primary hits
// (raster_surface_buffer, ray_surface_buffer) — so that both draw the same lines by the same rule.
//
// The rule, between each pixel p and its right and lower neighbours q, on the eye-space depth z (along
// the view axis) and w = 1/z under perspective, w = z under an orthographic camera — w is affine across
// a plane on screen, so a plane has equal steps of w from pixel to pixel:
//   silhouette  one of p, q sees the scene and the other does not            → the one that sees it
//               both see it, the step |w_q − w_p| is more than twice the steps on either side of the
//               pair (|w_p − w_p−1|, |w_q+1 − w_q|), and the depths differ by more than 1%
//               (|z_q − z_p| > 0.01·min(z_p, z_q))                            → the nearer of the two
//   crease      otherwise, both see it and their face normals are more than the crease angle apart
//               (N_p·N_q < cos θ)                                                → p
// Each edge pixel then grows to a width × width square (offsets −⌊(w−1)/2⌋ … ⌊w/2⌋), and the lines are
// painted in the outline's colour (alpha 1 where the picture has coverage).
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/core/math.hpp"
#include "shadelab/image/image.hpp"

namespace shadelab {

// What each pixel centre sees: the eye-space depth of the nearest surface (its distance along the view
// axis; 0 where nothing) and its unit face normal (world space; zero where nothing).
struct SurfaceBuffer {
  int width = 0;
  int height = 0;
  bool perspective = true;  // false: an orthographic camera
  std::vector<float> depth;
  std::vector<Vec3> normal;

  SurfaceBuffer() = default;
  SurfaceBuffer(int w, int h, bool perspective_camera = true)
      : width(w), height(h), perspective(perspective_camera),
        depth(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0.0f), normal(depth.size(), Vec3(0.0f)) {}
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }
  bool covered(std::size_t i) const { return depth[i] > 0.0f; }
};

// 1 on each edge pixel before the width is applied (the rule above), 0 elsewhere.
std::vector<std::uint8_t> edge_pixels(const SurfaceBuffer& surface, float crease_angle_degrees);
// The edge pixels grown to width × width squares.
std::vector<std::uint8_t> widen_edges(const std::vector<std::uint8_t>& edges, int image_width, int image_height,
                                      int width);
// Paints `colour` on every pixel of `mask` (alpha 1 there where the image has coverage).
void draw_lines(Image& image, const std::vector<std::uint8_t>& mask, Vec3 colour);

}  // namespace shadelab
