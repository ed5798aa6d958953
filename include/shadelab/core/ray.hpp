// shadelab/core/ray.hpp — rays r(t) = r0 + t·rd with a unit direction rd.
#pragma once

#include "shadelab/core/math.hpp"

namespace shadelab {

struct Ray {
  Vec3 origin{0.0f};
  Vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
  float t_min = 0.0f;
  float t_max = std::numeric_limits<float>::infinity();

  // r(t) = r0 + t·rd
  Vec3 at(float t) const { return origin + t * direction; }
};

// A ray from `origin` toward `through`; the direction is normalised here.
inline Ray ray_through(Vec3 origin, Vec3 through) {
  return Ray{origin, glm::normalize(through - origin)};
}

}  // namespace shadelab
