// src/ray/accelerator.cpp — resolving and building the chosen triangle accelerator.
#include "shadelab/ray/accelerator.hpp"

#include "shadelab/core/error.hpp"

namespace shadelab {

Accelerator resolve_accelerator(Accelerator requested) {
  if (requested == Accelerator::automatic) return embree_available() ? Accelerator::embree : Accelerator::bvh;
  if (requested == Accelerator::embree && !embree_available())
    throw InputError({}, "accel",
                     "embree is not built into this shadelab (install libembree-dev and rebuild); use bvh");
  return requested;
}

SceneAccelerator::SceneAccelerator(std::span<const WorldTriangle> triangles, Accelerator requested, int threads) {
  if (resolve_accelerator(requested) == Accelerator::embree) chosen_.emplace<EmbreeAccelerator>(triangles, threads);
  else chosen_.emplace<Bvh>(triangles, threads);
}

}  // namespace shadelab
