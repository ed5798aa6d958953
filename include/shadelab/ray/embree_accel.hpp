// shadelab/ray/embree_accel.hpp — the same queries as the BVH, answered by Intel's Embree.
//
// Owns: one Embree device and scene over world-space triangles, and the mapping of Embree's hits to
// TriangleHit (barycentrics (1−u−v, u, v) = (b0, b1, b2), back faces culled by a filter). Must not
// touch: shading, scenes. Embree's own headers stay in the .cpp; a build without Embree
// (SHADELAB_HAVE_EMBREE undefined) still has this class, whose constructor then throws.
#pragma once

#include <span>

#include "shadelab/core/ray.hpp"
#include "shadelab/ray/bvh.hpp"

// Embree's opaque handles (rtcore_device.h, rtcore_scene.h), declared here to keep its headers private.
struct RTCDeviceTy;
struct RTCSceneTy;

namespace shadelab {

// Whether this build has Embree (the CMake option SHADELAB_WITH_EMBREE found libembree-dev).
bool embree_available();

class EmbreeAccelerator {
 public:
  // A robust (watertight) scene over `triangles` at Embree's medium build quality, built with
  // `threads` threads (0 = all cores). Throws std::runtime_error where Embree is not built in.
  explicit EmbreeAccelerator(std::span<const WorldTriangle> triangles, int threads = 0);
  EmbreeAccelerator(EmbreeAccelerator&& other) noexcept;
  EmbreeAccelerator& operator=(EmbreeAccelerator&& other) noexcept;
  EmbreeAccelerator(const EmbreeAccelerator&) = delete;
  EmbreeAccelerator& operator=(const EmbreeAccelerator&) = delete;
  ~EmbreeAccelerator();

  // The nearest hit with t in (ray.t_min, ray.t_max); triangle ids index the span given to the build.
  TriangleHit intersect(const Ray& ray, TraceOptions options = {}) const;
  // Whether anything at all lies on the ray within (t_min, t_max), either facing (rtcOccluded1).
  bool occluded(const Ray& ray) const;

 private:
  void release();
  RTCDeviceTy* device_ = nullptr;
  RTCSceneTy* scene_ = nullptr;
};

static_assert(TriangleAccelerator<EmbreeAccelerator>);

}  // namespace shadelab
