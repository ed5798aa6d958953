// What the batched-shading tests light with: three lights (directional, attenuated point, spot cone)
// and a material whose back differs from its front, so that shading the wrong side shows.
#pragma once

#include <cmath>
#include <vector>

#include "shadelab/scene/material.hpp"
#include "shadelab/shading/lighting.hpp"

namespace shadelab::test {

inline std::vector<ShadingLight> batch_test_lights() {
  std::vector<ShadingLight> lights(3);
  lights[0].position = Vec4(0.0f, 0.6f, 0.8f, 0.0f);
  lights[0].diffuse = lights[0].specular = Vec3(0.7f, 0.6f, 0.5f);
  lights[1].position = Vec4(2.0f, 3.0f, 1.0f, 1.0f);
  lights[1].diffuse = lights[1].specular = Vec3(0.3f, 0.4f, 0.9f);
  lights[1].attenuation = Vec3(1.0f, 0.1f, 0.02f);
  lights[2].position = Vec4(-1.0f, 2.0f, 2.0f, 1.0f);
  lights[2].diffuse = lights[2].specular = Vec3(0.5f);
  lights[2].spot_direction = glm::normalize(Vec3(1.0f, -2.0f, -2.0f));
  lights[2].spot_cos_cutoff = std::cos(0.5f);
  lights[2].spot_exponent = 8.0f;
  return lights;
}

inline Material batch_test_material() {
  Material material;
  material.front.specular = Vec3(0.5f);
  material.front.shininess = 40.0f;
  material.back = material.front;
  material.back.diffuse = Vec3(0.1f, 0.9f, 0.2f);  // a back side of its own, so picking the wrong one shows
  return material;
}

}  // namespace shadelab::test
