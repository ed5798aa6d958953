// shadelab/ray/accelerator.hpp — the triangle accelerator a render's settings chose.
//
// Owns: choosing between Embree and the project's own BVH (RenderSettings::accelerator) and holding
// the chosen one by value, so that the ray back ends call one type with a predictable branch
// instead of a virtual call. Must not touch: shading, scenes.
#pragma once

#include <span>
#include <variant>

#include "shadelab/ray/bvh.hpp"
#include "shadelab/ray/embree_accel.hpp"
#include "shadelab/scene/settings.hpp"

namespace shadelab {

// The accelerator `requested` stands for in this build: automatic is Embree where it is built in,
// else the BVH. Throws InputError for embree in a build without it.
Accelerator resolve_accelerator(Accelerator requested);

class SceneAccelerator {
 public:
  SceneAccelerator() = default;  // an empty BVH: every ray misses
  SceneAccelerator(std::span<const WorldTriangle> triangles, Accelerator requested, int threads = 0);

  TriangleHit intersect(const Ray& ray, TraceOptions options = {}) const {
    if (const auto* embree = std::get_if<EmbreeAccelerator>(&chosen_)) return embree->intersect(ray, options);
    return std::get<Bvh>(chosen_).intersect(ray, options);
  }
  bool occluded(const Ray& ray) const {
    if (const auto* embree = std::get_if<EmbreeAccelerator>(&chosen_)) return embree->occluded(ray);
    return std::get<Bvh>(chosen_).occluded(ray);
  }
  // embree or bvh (never automatic).
  Accelerator kind() const { return std::holds_alternative<EmbreeAccelerator>(chosen_) ? Accelerator::embree : Accelerator::bvh; }

 private:
  std::variant<Bvh, EmbreeAccelerator> chosen_;
};
static_assert(TriangleAccelerator<SceneAccelerator>);

}  // namespace shadelab
