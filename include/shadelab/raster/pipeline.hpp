// shadelab/raster/pipeline.hpp — the raster pipeline, end to end, for any shader.
//
// Owns: draw(), the order of the stages and how work is split over threads. The stages hold the detail:
//   vertex.hpp  vertex stage, primitive assembly, facing, per-primitive stage
//   clip.hpp    trivial reject by outcodes, clipping in homogeneous clip space (near/far exact, guard band)
//   setup.hpp   perspective divide, viewport, snapping, TriangleSetup (edge functions + planes)
//   bin.hpp     binning of triangles to screen tiles, in submission order
//   tile.hpp    per-tile rasterization with the depth test, fragment stage
// Vertices and triangles are processed in fixed-size chunks and tiles in parallel; the image does not
// depend on the number of threads.
#pragma once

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

// Draws the triangles of `mesh` with `shader` into `target`.
template <RasterShader S>
void draw(const S& shader, const MeshView& mesh, RenderTarget& target, const DrawOptions& options = {}) {
  validate_mesh_view(mesh);
  assert(!ShaderTraits<S>::writes_colour || target.has_colour());  // a colour shader needs a colour image
  const Viewport viewport{target.width(), target.height()};
  const TileGrid grid = make_tile_grid(viewport.width, viewport.height);
  const ShadedVertices<S> shaded = vertex_stage(shader, mesh, options.threads);  // 1. vertex stage

  std::vector<TriangleChunk<S>> chunks(chunk_count(mesh.triangle_count(), kTriangleChunk));
  parallel_for(chunks.size(), options.threads, [&](std::size_t c) {
    TriangleChunk<S>& chunk = chunks[c];
    const std::size_t end = std::min(mesh.triangle_count(), (c + 1) * kTriangleChunk);
    chunk.reserve(end - c * kTriangleChunk);
    for (std::size_t t = c * kTriangleChunk; t < end; ++t) {
      const AssembledTriangle<S> tri = assemble_triangle(shaded, mesh, t, options.first_primitive_id);
      const TriangleOutcodes codes = classify(tri.clip_positions);  // trivial reject, facing, culling
      if (codes.trivially_rejected() || tri.degenerate() || culled(tri.front_facing(), options.cull)) continue;
      const TriangleConstants<S> constants = primitive_stage(shader, tri);
      const ClipPolygon<S::varying_count> polygon = clip_triangle(tri.vertices, codes.planes_to_clip());  // 2.
      for (int i = 1; i + 1 < polygon.size; ++i) {  // the clipped polygon as a fan around its first vertex
        const std::array<const ClipVertex<S::varying_count>*, 3> fan{&polygon[0], &polygon[i], &polygon[i + 1]};
        std::array<WindowVertex, 3> window;
        for (int k = 0; k < 3; ++k)  // 3. perspective divide, 4. viewport
          window[k] = viewport_transform(viewport, perspective_divide(fan[k]->position));
        if (auto setup = setup_triangle<S>(viewport, window, fan, constants)) chunk.add(*setup);  // 5. setup
      }
    }
    chunk.bins = bin_triangles(chunk.bounds, grid);  // 6. binning
  });

  parallel_for(grid.tile_count(), options.threads, [&](std::size_t tile) {  // 7. tiles: depth test, fragments
    const PixelRect rect = grid.tile_rect(tile);
    for (const TriangleChunk<S>& chunk : chunks)  // chunks in order, each tile list in order: submission order
      for (std::uint32_t s : chunk.bins.triangles_in(tile))
        rasterize_in_tile(shader, chunk.setups[s], rect, target, options.depth_test);
  });
}

// The triangles of one chunk after setup, with their bounds apart for binning.
template <RasterShader S>
struct TriangleChunk {
  std::vector<TriangleSetup<S>> setups;
  std::vector<PixelRect> bounds;
  TileBins bins;

  void reserve(std::size_t n) {
    setups.reserve(n);
    bounds.reserve(n);
  }
  void add(const TriangleSetup<S>& setup) {
    setups.push_back(setup);
    bounds.push_back(setup.bounds);
  }
};

}  // namespace shadelab
