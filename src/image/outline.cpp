#include "shadelab/image/outline.hpp"

#include <algorithm>
#include <cmath>

namespace shadelab {
namespace {

constexpr float kJumpFactor = 2.0f;     // a step of w this many times its neighbours' is a discontinuity...
constexpr float kMinRelativeJump = 0.01f;  // ...where the depths differ by more than this fraction

// The pair (a, b) — b one step past a along a row or column — and the pixels one step before a and past
// b (or none at the image's border, `before`/`after` < 0).
struct Pair {
  std::size_t a, b;
  long before, after;
};

// w: 1/z under perspective, z under an orthographic camera — affine across a plane on screen.
float affine_depth(const SurfaceBuffer& s, std::size_t i) { return s.perspective ? 1.0f / s.depth[i] : s.depth[i]; }

// Whether the depth jumps from a to b: by more than 1%, and by a step of w more than twice those beside.
bool depth_jumps(const SurfaceBuffer& s, const Pair& p) {
  const float za = s.depth[p.a], zb = s.depth[p.b];
  if (!(std::abs(zb - za) > kMinRelativeJump * std::min(za, zb))) return false;
  const float step = std::abs(affine_depth(s, p.b) - affine_depth(s, p.a));
  float beside = 0.0f;
  if (p.before >= 0 && s.covered(static_cast<std::size_t>(p.before)))
    beside = std::max(beside, std::abs(affine_depth(s, p.a) - affine_depth(s, static_cast<std::size_t>(p.before))));
  if (p.after >= 0 && s.covered(static_cast<std::size_t>(p.after)))
    beside = std::max(beside, std::abs(affine_depth(s, static_cast<std::size_t>(p.after)) - affine_depth(s, p.b)));
  return step > kJumpFactor * beside;
}

void mark_pair(const SurfaceBuffer& s, const Pair& p, float cos_crease, std::vector<std::uint8_t>& edges) {
  const bool seen_a = s.covered(p.a), seen_b = s.covered(p.b);
  if (seen_a != seen_b) {  // silhouette against nothing: the pixel that sees the scene
    edges[seen_a ? p.a : p.b] = 1;
    return;
  }
  if (!seen_a) return;
  if (depth_jumps(s, p)) {  // silhouette against something further: the nearer pixel
    edges[s.depth[p.a] <= s.depth[p.b] ? p.a : p.b] = 1;
    return;
  }
  if (glm::dot(s.normal[p.a], s.normal[p.b]) < cos_crease) edges[p.a] = 1;  // crease
}

}  // namespace

std::vector<std::uint8_t> edge_pixels(const SurfaceBuffer& s, float crease_angle_degrees) {
  std::vector<std::uint8_t> edges(s.depth.size(), 0);
  const float cos_crease = std::cos(radians(crease_angle_degrees));
  const long w = s.width;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const std::size_t i = s.index(x, y);
      const long li = static_cast<long>(i);
      if (x + 1 < s.width)
        mark_pair(s, Pair{i, i + 1, x > 0 ? li - 1 : -1, x + 2 < s.width ? li + 2 : -1}, cos_crease, edges);
      if (y + 1 < s.height)
        mark_pair(s, Pair{i, i + static_cast<std::size_t>(w), y > 0 ? li - w : -1, y + 2 < s.height ? li + 2 * w : -1},
                  cos_crease, edges);
    }
  return edges;
}

std::vector<std::uint8_t> widen_edges(const std::vector<std::uint8_t>& edges, int image_width, int image_height,
                                      int width) {
  if (width <= 1) return edges;
  std::vector<std::uint8_t> out(edges.size(), 0);
  const int lo = -(width - 1) / 2, hi = width / 2;
  for (int y = 0; y < image_height; ++y)
    for (int x = 0; x < image_width; ++x) {
      if (!edges[static_cast<std::size_t>(y) * static_cast<std::size_t>(image_width) + static_cast<std::size_t>(x)])
        continue;
      for (int dy = lo; dy <= hi; ++dy)
        for (int dx = lo; dx <= hi; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u >= 0 && u < image_width && v >= 0 && v < image_height)
            out[static_cast<std::size_t>(v) * static_cast<std::size_t>(image_width) + static_cast<std::size_t>(u)] = 1;
        }
    }
  return out;
}

void draw_lines(Image& image, const std::vector<std::uint8_t>& mask, Vec3 colour) {
  for (std::size_t i = 0; i < mask.size() && i < image.pixels.size(); ++i) {
    if (!mask[i]) continue;
    image.pixels[i] = colour;
    if (image.has_alpha()) image.alpha[i] = 1.0f;
  }
}

}  // namespace shadelab
