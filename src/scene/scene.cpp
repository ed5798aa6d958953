#include "shadelab/scene/scene.hpp"

#include <string>

#include "shadelab/core/error.hpp"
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

void validate_object_indices(const Scene& scene) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    const std::string where = "objects[" + std::to_string(i) + "]";
    if (object.mesh >= scene.meshes.size())
      throw InputError(scene.name, where, "mesh index " + std::to_string(object.mesh) + " is out of range");
    if (object.material >= scene.materials.size())
      throw InputError(scene.name, where, "material index " + std::to_string(object.material) + " is out of range");
  }
}

std::vector<Light> lights_for_global_illumination(const std::vector<Light>& lights) {
  std::vector<Light> out;
  for (const Light& l : lights)
    if (l.enabled && !l.area_proxy) out.push_back(l);
  return out;
}

}  // namespace shadelab
