#include "shadelab/scene/scene.hpp"

#include "shadelab/core/transform.hpp"

namespace shadelab {

std::size_t Scene::triangle_count() const {
  std::size_t n = 0;
  for (const Object& o : objects) n += meshes[o.mesh].triangle_count();
  return n;
}

Bounds Scene::bounds() const {
  Bounds b;
  for (const Object& o : objects)
    for (const Vec3& p : meshes[o.mesh].positions) b.extend(transform_point(o.transform, p));
  return b;
}

}  // namespace shadelab
