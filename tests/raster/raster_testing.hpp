// Helpers for the raster tests: triangles given in window coordinates, and small test shaders.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/raster/pipeline.hpp"

namespace raster_testing {

using namespace shadelab;

// Triangles as plain arrays, viewed as a MeshView.
struct TriangleSoup {
  std::vector<Vec3> positions;
  std::vector<Vec2> uvs;
  std::vector<std::uint32_t> indices;

  void add(Vec3 a, Vec3 b, Vec3 c) {
    const auto base = static_cast<std::uint32_t>(positions.size());
    positions.insert(positions.end(), {a, b, c});
    indices.insert(indices.end(), {base, base + 1, base + 2});
  }
  MeshView view() const { return MeshView{positions, {}, uvs, indices}; }
};

// Window position (x right, y down, pixels) to NDC, so that the pipeline's viewport maps it back exactly
// (for coordinates in quarter pixels and power-of-two sizes).
inline Vec3 ndc_of_window(int width, int height, double x, double y, double z_ndc = 0.0) {
  return Vec3(static_cast<float>(2.0 * x / width - 1.0), static_cast<float>(1.0 - 2.0 * y / height),
              static_cast<float>(z_ndc));
}

// Positions are already NDC (w = 1); the colour is white.
struct PassThroughShader {
  static constexpr int varying_count = 0;
  Vec4 vertex(const VertexInput& in, Varyings<0>&) const { return Vec4(in.position, 1.0f); }
  Vec3 fragment(const Varyings<0>&, const FragmentContext&) const { return Vec3(1.0f); }
};

// Counts how often each pixel is written (draw with depth_test = false). Each pixel belongs to one tile,
// so the counts are written by one thread only.
struct CountingShader {
  static constexpr int varying_count = 0;
  std::vector<int>* counts = nullptr;
  int width = 0;
  Vec4 vertex(const VertexInput& in, Varyings<0>&) const { return Vec4(in.position, 1.0f); }
  Vec3 fragment(const Varyings<0>&, const FragmentContext& ctx) const {
    ++(*counts)[static_cast<std::size_t>(ctx.y * width + ctx.x)];
    return Vec3(1.0f);
  }
};

// Counts per pixel after drawing `soup` with the counting shader.
inline std::vector<int> coverage_counts(const TriangleSoup& soup, int width, int height, int threads = 1) {
  std::vector<int> counts(static_cast<std::size_t>(width * height), 0);
  RenderTarget target(width, height);
  DrawOptions options;
  options.depth_test = false;
  options.threads = threads;
  draw(CountingShader{&counts, width}, soup.view(), target, options);
  return counts;
}

}  // namespace raster_testing
