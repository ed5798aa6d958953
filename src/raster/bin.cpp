#include "shadelab/raster/bin.hpp"


namespace shadelab {

TileBins bin_triangles(std::span<const PixelRect> bounds, const TileGrid& grid) {
  TileBins bins;
  bin_triangles(bounds, grid, bins);
  return bins;
}

void bin_triangles(std::span<const PixelRect> bounds, const TileGrid& grid, TileBins& bins) {
  bins.offsets.assign(grid.tile_count() + 1, 0);
  bins.triangles.clear();
  if (bounds.empty()) return;
  // Two passes of a counting sort: count per tile, prefix-sum, then fill in submission order. Most
  // triangles touch one tile: that case skips the loops.
  const std::size_t columns = static_cast<std::size_t>(grid.columns);
  const int size = grid.tile_size;
  auto for_each_tile = [&](const PixelRect& r, auto&& f) {
    const int tx0 = r.min_x / size, ty0 = r.min_y / size;
    const int tx1 = r.max_x / size, ty1 = r.max_y / size;
    if (tx0 == tx1 && ty0 == ty1) {
      f(static_cast<std::size_t>(ty0) * columns + static_cast<std::size_t>(tx0));
      return;
    }
    for (int ty = ty0; ty <= ty1; ++ty)
      for (int tx = tx0; tx <= tx1; ++tx) f(static_cast<std::size_t>(ty) * columns + static_cast<std::size_t>(tx));
  };
  for (const PixelRect& r : bounds) for_each_tile(r, [&](std::size_t t) { ++bins.offsets[t + 1]; });
  for (std::size_t t = 0; t < grid.tile_count(); ++t) bins.offsets[t + 1] += bins.offsets[t];
  bins.triangles.resize(bins.offsets.back());
  bins.cursor.assign(bins.offsets.begin(), bins.offsets.end() - 1);
  for (std::uint32_t i = 0; i < bounds.size(); ++i)
    for_each_tile(bounds[i], [&](std::size_t t) { bins.triangles[bins.cursor[t]++] = i; });
}

}  // namespace shadelab
