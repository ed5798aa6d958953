// shadelab/core/parallel.hpp — the one place where shadelab owns threads.
//
// Work is split into independent items (tiles, chunks of triangles) handed out by an atomic counter.
// The result never depends on the number of threads: each item writes only its own output.
// Stage code never creates threads or uses atomics itself. Owns the one tile loop of the renderers
// (parallel_for_tiles): the rasterizer, the ray caster and the path tracer cut the image the same way.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>

namespace shadelab {

// The number of hardware threads (at least 1).
int hardware_threads();

// At most this many threads per hardware thread: more only cost memory and switching (and may not start).
inline constexpr int kMaxThreadsPerCore = 4;

// A requested thread count resolved: 0 means all hardware threads; more than kMaxThreadsPerCore per
// hardware thread is capped there. A thread the system refuses to start is not an error: the work runs on
// the threads that did start.
int resolve_threads(int requested);

// Calls body(i) for every i in [0, count), on `threads` threads (0: all cores; 1: the calling thread only).
// Exceptions thrown by `body` are rethrown on the calling thread after all workers stop.
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& body);

// An inclusive rectangle of pixels; empty when min > max.
struct PixelRect {
  int min_x = 0, min_y = 0, max_x = -1, max_y = -1;

  bool empty() const { return min_x > max_x || min_y > max_y; }
};

inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  return PixelRect{std::max(a.min_x, b.min_x), std::max(a.min_y, b.min_y), std::min(a.max_x, b.max_x),
                   std::min(a.max_y, b.max_y)};
}

// A width × height image cut into tile_size² tiles, numbered row-major; the last column and row are
// clipped to the image.
struct TileGrid {
  int width = 0, height = 0;   // pixels
  int tile_size = 1;           // pixels on a side
  int columns = 0, rows = 0;   // tiles: ceil(width / tile_size), ceil(height / tile_size)

  std::size_t tile_count() const { return static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows); }
  // The pixels of tile `index`, clipped to the image.
  PixelRect tile_rect(std::size_t index) const;
};

TileGrid make_tile_grid(int width, int height, int tile_size);

// Calls fn(tile, rect) once for every tile of `grid`, on `threads` threads (as parallel_for). The tiles
// cover every pixel exactly once; each call should write only its own pixels.
void parallel_for_tiles(const TileGrid& grid, int threads, const std::function<void(std::size_t, const PixelRect&)>& fn);
// The same over a width × height image cut into tile_size² tiles, for loops that need only the pixels.
void parallel_for_tiles(int width, int height, int tile_size, int threads,
                        const std::function<void(const PixelRect&)>& fn);

}  // namespace shadelab
