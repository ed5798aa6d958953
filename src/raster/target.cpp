#include "shadelab/raster/target.hpp"

#include <string>

#include "shadelab/core/error.hpp"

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

RenderTarget::RenderTarget(int width, int height, Vec3 background)
    : colour(checked_width(width, height), height, background),
      depth(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 1.0f) {}

RenderTarget RenderTarget::depth_only(int width, int height) {
  RenderTarget target(1, 1);
  target.colour = Image();
  target.colour.width = checked_width(width, height);
  target.colour.height = height;
  target.depth.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 1.0f);
  return target;
}

void RenderTarget::clear(Vec3 background) {
  std::fill(colour.pixels.begin(), colour.pixels.end(), background);
  std::fill(depth.begin(), depth.end(), 1.0f);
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
