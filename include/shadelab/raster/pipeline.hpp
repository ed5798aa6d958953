// shadelab/raster/pipeline.hpp — the raster pipeline, end to end, for any shader.
//
// Owns: draw(), the order of the stages and how work is split over threads. The stages hold the detail:
//   vertex.hpp  vertex stage, primitive assembly, facing, per-primitive stage
//   clip.hpp    trivial reject by outcodes, clipping in homogeneous clip space (near/far exact, guard band)
//   setup.hpp   perspective divide, viewport, snapping, TriangleSetup (edge functions + planes)
//   bin.hpp     binning of triangles to screen tiles, in submission order
//   tile.hpp    per-tile rasterization with the depth test, fragment stage
// Vertices and triangles are processed in fixed-size chunks and tiles in parallel. Triangles go through
// in batches of chunks — set up and binned, then rasterized tile by tile — batch after batch in
// submission order, so the image does not depend on the number of threads.
#pragma once

#include <algorithm>
#include <cassert>
#include <vector>

#include "shadelab/core/parallel.hpp"
#include "shadelab/raster/bin.hpp"
#include "shadelab/raster/clip.hpp"
#include "shadelab/raster/setup.hpp"
#include "shadelab/raster/shader.hpp"
#include "shadelab/raster/target.hpp"
#include "shadelab/raster/tile.hpp"
#include "shadelab/raster/vertex.hpp"

namespace shadelab {

template <RasterShader S> struct TriangleChunk;
template <RasterShader S>
void setup_triangle_pieces(const S& shader, const ShadedVertices<S>& shaded, const MeshView& mesh, std::size_t t,
                           const Viewport& viewport, const DrawOptions& options, TriangleChunk<S>& chunk);

// Chunks set up, then rasterized, together: a batch of kBatchChunks·kTriangleChunk triangles. Bounding
// the triangles in flight bounds the setup memory (~6 MB for Gouraud) whatever the mesh's size, so a
// million-triangle draw reuses the same warm pages instead of faulting in ~200 MB of fresh ones.
inline constexpr std::size_t kBatchChunks = 8;

// Draws the triangles of `mesh` with `shader` into `target`.
template <RasterShader S>
void draw(const S& shader, const MeshView& mesh, RenderTarget& target, const DrawOptions& options = {}) {
  validate_mesh_view(mesh);
  assert(!ShaderTraits<S>::writes_colour || target.has_colour());  // a colour shader needs a colour image
  const Viewport viewport{target.width(), target.height()};
  const TileGrid grid = make_tile_grid(viewport.width, viewport.height);
  const ShadedVertices<S> shaded = vertex_stage(shader, mesh, options.threads);  // 1. vertex stage

  const std::size_t triangles = mesh.triangle_count();
  std::vector<TriangleChunk<S>> chunks(std::min(kBatchChunks, chunk_count(triangles, kTriangleChunk)));
  for (std::size_t first = 0; first < triangles; first += kBatchChunks * kTriangleChunk) {  // batches in order
    const std::size_t batch_chunks = std::min(kBatchChunks, chunk_count(triangles - first, kTriangleChunk));
    parallel_for(batch_chunks, options.threads, [&](std::size_t c) {  // 2.–5. per triangle, 6. binning
      TriangleChunk<S>& chunk = chunks[c];
      chunk.clear();
      const std::size_t begin = first + c * kTriangleChunk, end = std::min(triangles, begin + kTriangleChunk);
      for (std::size_t t = begin; t < end; ++t) setup_triangle_pieces(shader, shaded, mesh, t, viewport, options, chunk);
      bin_triangles(chunk.bounds, grid, chunk.bins);
    });
    parallel_for_tiles(grid, options.threads, [&](std::size_t tile, const PixelRect& rect) {  // 7. tiles: depth test, fragments
      bool touched = false;  // a deferred depth clear (target.hpp) waits for a tile's first triangle
      for (std::size_t c = 0; c < batch_chunks && !touched; ++c) touched = !chunks[c].bins.triangles_in(tile).empty();
      if (!touched) return;
      target.prepare_tile(tile, rect);
      for (std::size_t c = 0; c < batch_chunks; ++c)  // chunks in order, each tile list in order: submission order
        for (std::uint32_t s : chunks[c].bins.triangles_in(tile))
          rasterize_in_tile(shader, chunks[c].setups[s], rect, target, options.depth_test);
    });
  }
}

// The triangles of one chunk after setup, with their bounds apart for binning. Cleared, never freed,
// between batches: a draw allocates its setup memory once, not once per batch.
template <RasterShader S>
struct TriangleChunk {
  std::vector<TriangleSetup<S>> setups;
  std::vector<PixelRect> bounds;
  TileBins bins;

  void clear() {
    setups.clear();
    bounds.clear();
    reserve_large(setups, kTriangleChunk);  // a clipped triangle may add pieces: push_back still grows
    reserve_large(bounds, kTriangleChunk);
  }
};

// Stages 1–5 for triangle t: assembly, trivial reject, facing and culling, the per-primitive stage, then
// clipping (against only the planes it crosses), divide, viewport and setup of each piece.
template <RasterShader S>
void setup_triangle_pieces(const S& shader, const ShadedVertices<S>& shaded, const MeshView& mesh, std::size_t t,
                           const Viewport& viewport, const DrawOptions& options, TriangleChunk<S>& chunk) {
  using Vertex = ClipVertex<S::varying_count>;
  const AssembledTriangle<S> tri = assemble_triangle(shaded, mesh, t, options.first_primitive_id);
  const TriangleOutcodes& codes = tri.outcodes;
  if (codes.trivially_rejected() || tri.degenerate() || culled(tri.front_facing(), options.cull)) return;
  const TriangleConstants<S> constants = primitive_stage(shader, tri);
  const auto setup_piece = [&](std::array<const Vertex*, 3> piece) {
    std::array<WindowVertex, 3> window;
    for (int k = 0; k < 3; ++k)  // 3. perspective divide, 4. viewport
      window[k] = viewport_transform(viewport, perspective_divide(piece[k]->position));
    TriangleSetup<S>& setup = chunk.setups.emplace_back();  // 5. setup, in place
    if (setup_triangle<S>(viewport, window, piece, constants, setup)) chunk.bounds.push_back(setup.bounds);
    else chunk.setups.pop_back();
  };
  // Almost every triangle crosses no clipping plane: it is its own one piece, and no polygon is built.
  if (codes.planes_to_clip() == 0) {
    setup_piece({&tri.vertices[0], &tri.vertices[1], &tri.vertices[2]});
    return;
  }
  const ClipPolygon<S::varying_count> polygon = clip_triangle(tri.vertices, codes.planes_to_clip());  // 2.
  for (int i = 1; i + 1 < polygon.size; ++i)  // the clipped polygon as a fan around its first vertex
    setup_piece({&polygon[0], &polygon[i], &polygon[i + 1]});
}

}  // namespace shadelab
