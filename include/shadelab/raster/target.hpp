// shadelab/raster/target.hpp — what a draw reads (a mesh view, options) and writes (a render target).
//
// Owns: RenderTarget (the linear colour image and its depth buffer, kept apart: the depth test touches
// only depth), MeshView (the vertex attributes of one draw as spans, structure of arrays) and
// DrawOptions. The pixel rectangles the stages pass around are core's (parallel.hpp). No stage logic
// lives here.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "shadelab/core/math.hpp"
#include "shadelab/core/parallel.hpp"  // PixelRect
#include "shadelab/image/image.hpp"
#include "shadelab/scene/mesh.hpp"
#include "shadelab/scene/settings.hpp"

namespace shadelab {

// A colour image with a depth buffer: colour starts as the background, depth as 1 (the far plane).
struct RenderTarget {
  Image colour;
  std::vector<float> depth;  // window depth z_win in [0, 1], row-major like colour

  RenderTarget(int width, int height, Vec3 background = Vec3(0.0f));
  // A target with a depth buffer only (colour has the size but no pixels), for depth-only shaders.
  static RenderTarget depth_only(int width, int height);
  int width() const { return colour.width; }
  int height() const { return colour.height; }
  bool has_colour() const { return !colour.pixels.empty(); }
  // Clears colour to `background` and depth to 1.
  void clear(Vec3 background);

  // A target whose depth buffer is cleared lazily, tile by tile (the tiles of make_tile_grid, bin.hpp):
  // draw() clears a tile's depth just before the first triangle that touches it, on the thread that
  // rasterizes the tile, so the depth test reads warm cache lines instead of an 8 MB (1080p) buffer a
  // serial fill has already pushed out of cache — and tiles no triangle touches are never written.
  // Until finish_depth_clear(), the depth of those tiles is unspecified: call it before reading depth.
  static RenderTarget with_deferred_depth_clear(int width, int height, Vec3 background = Vec3(0.0f));
  // Sets depth to 1 in the tiles still waiting for their clear (draw() calls this per tile it draws to;
  // a no-op on a target cleared up front). Only the thread that owns tile `tile` may call it.
  void prepare_tile(std::size_t tile, const PixelRect& rect) {
    if (!depth_pending_.empty() && depth_pending_[tile]) clear_tile_depth(tile, rect);
  }
  // Clears every tile still pending, in parallel; afterwards depth reads as if cleared up front.
  void finish_depth_clear(int threads = 0);

 private:
  void clear_tile_depth(std::size_t tile, const PixelRect& rect);

  // One flag per tile, 1 while its depth awaits its clear; empty when depth was cleared up front.
  // Bytes, not vector<bool>: tiles are cleared from different threads at once.
  std::vector<std::uint8_t> depth_pending_;
};

// The vertex attributes and triangles of one draw. `normals`, `uvs`, `colors` and `tangents` are empty
// or one per position.
struct MeshView {
  std::span<const Vec3> positions;
  std::span<const Vec3> normals;
  std::span<const Vec2> uvs;
  std::span<const std::uint32_t> indices;  // three per triangle
  std::span<const Vec3> colors = {};    // linear RGB vertex colours
  std::span<const Vec4> tangents = {};  // xyz tangent, w handedness (Mesh::tangents)

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

inline MeshView view_of(const Mesh& mesh) {
  return MeshView{mesh.positions, mesh.normals, mesh.uvs, mesh.indices, mesh.colors, mesh.tangents};
}

// Throws InputError when the view is inconsistent (an index out of range, attribute counts that differ
// from the position count, an index count that is not a multiple of 3).
void validate_mesh_view(const MeshView& mesh);

struct DrawOptions {
  CullMode cull = CullMode::none;
  bool depth_test = true;  // GL_LESS with depth writes; false: every covered pixel is written, depth untouched
  int threads = 0;         // 0 = all cores
  std::uint32_t first_primitive_id = 0;  // added to each triangle's index for FragmentContext::primitive_id
};

// Asks the kernel to back [data, data + bytes) with huge pages where it can (Linux transparent huge
// pages; nothing elsewhere). Large fresh buffers — a 1080p colour image is 25 MB — otherwise take one
// page fault per 4 KiB on first touch, which cost more than writing them.
void advise_huge_pages(const void* data, std::size_t bytes);

// Makes room for n elements without touching them, on huge pages where the buffer is large; the
// elements written next (assign, resize, push_back) then fault in 2 MiB at a time.
template <class T>
void reserve_large(std::vector<T>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace shadelab
