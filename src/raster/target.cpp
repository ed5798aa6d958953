#include "shadelab/raster/target.hpp"

#include <cstdint>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "shadelab/core/error.hpp"
#include "shadelab/core/parallel.hpp"
#include "shadelab/raster/bin.hpp"

namespace shadelab {

namespace {

// The width, once the size is known to be sane (checked before anything is allocated).
int checked_width(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw InputError({}, "settings", "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                         " is out of range; expected 1.." + std::to_string(kMaxImageSide) +
                                         " on each side");
  return width;
}

}  // namespace

void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21;
  if (bytes < 2 * kHugePage) return;
  // Only whole huge pages inside the buffer: madvise wants an aligned start, and the rest is not ours.
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advice: failure is harmless
#else
  (void)data;
  (void)bytes;
#endif
}

RenderTarget::RenderTarget(int width, int height, Vec3 background) {
  colour.width = checked_width(width, height);
  colour.height = height;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  reserve_large(colour.pixels, n);
  colour.pixels.assign(n, background);
  reserve_large(depth, n);
  depth.assign(n, 1.0f);
}

RenderTarget RenderTarget::depth_only(int width, int height) {
  RenderTarget target(1, 1);
  target.colour = Image();
  target.colour.width = checked_width(width, height);
  target.colour.height = height;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  target.depth = std::vector<float>();
  reserve_large(target.depth, n);
  target.depth.assign(n, 1.0f);
  return target;
}

void RenderTarget::clear(Vec3 background) {
  std::fill(colour.pixels.begin(), colour.pixels.end(), background);
  std::fill(depth.begin(), depth.end(), 1.0f);
  depth_pending_.clear();
}

RenderTarget RenderTarget::with_deferred_depth_clear(int width, int height, Vec3 background) {
  RenderTarget target(1, 1);
  target.colour = Image();
  target.colour.width = checked_width(width, height);
  target.colour.height = height;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  reserve_large(target.colour.pixels, n);
  target.colour.pixels.assign(n, background);
  // The depth values are written by the tile clears; resize's zeroing is one memset, far cheaper
  // than the element-wise fill it replaces, and leaves the pages faulted in for the tiles.
  target.depth = std::vector<float>();
  reserve_large(target.depth, n);
  target.depth.resize(n);
  target.depth_pending_.assign(make_tile_grid(width, height).tile_count(), 1);
  return target;
}

void RenderTarget::clear_tile_depth(std::size_t tile, const PixelRect& rect) {
  const std::size_t stride = static_cast<std::size_t>(width());
  const std::size_t row_width = static_cast<std::size_t>(rect.max_x - rect.min_x + 1);
  for (int y = rect.min_y; y <= rect.max_y; ++y) {
    float* row = depth.data() + static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(rect.min_x);
    std::fill(row, row + row_width, 1.0f);
  }
  depth_pending_[tile] = 0;
}

void RenderTarget::finish_depth_clear(int threads) {
  if (depth_pending_.empty()) return;
  const TileGrid grid = make_tile_grid(width(), height());
  parallel_for_tiles(grid, threads, [&](std::size_t tile, const PixelRect& rect) { prepare_tile(tile, rect); });
  depth_pending_.clear();
}

void validate_mesh_view(const MeshView& mesh) {
  const std::size_t n = mesh.vertex_count();
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    throw InputError("mesh has " + std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) +
                     " positions; expected none or one per position");
  if (!mesh.uvs.empty() && mesh.uvs.size() != n)
    throw InputError("mesh has " + std::to_string(mesh.uvs.size()) + " texture coordinates for " +
                     std::to_string(n) + " positions; expected none or one per position");
  if (!mesh.colors.empty() && mesh.colors.size() != n)
    throw InputError("mesh has " + std::to_string(mesh.colors.size()) + " vertex colours for " + std::to_string(n) +
                     " positions; expected none or one per position");
  if (!mesh.tangents.empty() && mesh.tangents.size() != n)
    throw InputError("mesh has " + std::to_string(mesh.tangents.size()) + " tangents for " + std::to_string(n) +
                     " positions; expected none or one per position");
  if (mesh.indices.size() % 3 != 0)
    throw InputError("mesh has " + std::to_string(mesh.indices.size()) +
                     " indices; expected a multiple of 3 (three per triangle)");
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= n)
      throw InputError("mesh index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) +
                       "; expected less than the vertex count " + std::to_string(n));
}

}  // namespace shadelab
