// shadelab/raster/bin.hpp — screen tiles and the binning of triangles to them.
//
// Owns: the rasterizer's tile size (its TileGrid, core's parallel.hpp, is the unit of parallel
// rasterization) and TileBins,
// one chunk's triangles sorted by tile (a counting sort, so each tile's list keeps submission order).
// Rasterizing every tile by walking the chunks in order and each chunk's list for that tile gives every
// pixel its triangles in submission order, whatever the number of threads: images are bit-for-bit equal.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "shadelab/core/parallel.hpp"
#include "shadelab/raster/target.hpp"

namespace shadelab {

inline constexpr int kTileSize = 64;

// The screen cut into kTileSize² tiles.
inline TileGrid make_tile_grid(int width, int height) { return make_tile_grid(width, height, kTileSize); }

// The triangles of one chunk, by tile: tile t holds triangles[offsets[t] .. offsets[t+1]).
struct TileBins {
  std::vector<std::uint32_t> offsets;    // tile_count + 1
  std::vector<std::uint32_t> triangles;  // indices into the chunk's setups
  std::vector<std::uint32_t> cursor;     // the counting sort's scratch, kept for reuse

  std::span<const std::uint32_t> triangles_in(std::size_t tile) const {
    if (offsets.empty()) return {};
    return std::span<const std::uint32_t>(triangles).subspan(offsets[tile], offsets[tile + 1] - offsets[tile]);
  }
};

// Bins each triangle (given by its pixel bounds, in submission order) to every tile its bounds touch.
TileBins bin_triangles(std::span<const PixelRect> bounds, const TileGrid& grid);
// The same into `bins`, reusing its memory (a draw bins every batch into the same chunks).
void bin_triangles(std::span<const PixelRect> bounds, const TileGrid& grid, TileBins& bins);

}  // namespace shadelab
