// shadelab/scene/light.hpp — the light sources of a scene, in world space.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "shadelab/core/math.hpp"

namespace shadelab {

// Isotropic point light of radiant flux Φ = power·color (watts); radiant intensity I = Φ/4π.
struct PointLight {
  Vec3 position{0.0f};
  float power = 100.0f;
  Vec3 color{1.0f};
};

// Light travelling along `direction`; irradiance `intensity`·color on a surface facing it.
struct DirectionalLight {
  Vec3 direction{0.0f, -1.0f, 0.0f};
  Vec3 color{1.0f};
  float intensity = 1.0f;
};

// A point light restricted to a cone of half-angle `cutoff` around `direction`, falloff (cos α)^exponent.
struct SpotLight {
  Vec3 position{0.0f};
  Vec3 direction{0.0f, -1.0f, 0.0f};
  float power = 100.0f;
  Vec3 color{1.0f};
  float cutoff = 30.0f;  // degrees
  float exponent = 0.0f;
};

// An OpenGL 1.x light with exactly glLight's parameters (defaults of GL_LIGHT1..7).
// `position` is given in world space: w = 0 directional (pointing toward the light), w != 0 positional.
// `index` is the GL_LIGHTi it stands for, when a scene says so: GL_LIGHT0's defaults differ (diffuse and
// specular 1), so a scene file's light with "index": 0 and no colours lights like glEnable(GL_LIGHT0).
struct GlLight {
  static constexpr int kOpenGlLights = 8;  // GL_MAX_LIGHTS in every OpenGL 1.x implementation of note
  Vec4 position{0.0f, 0.0f, 1.0f, 0.0f};
  Vec3 ambient{0.0f};
  Vec3 diffuse{0.0f};
  Vec3 specular{0.0f};
  Vec3 attenuation{1.0f, 0.0f, 0.0f};  // kc, kl, kq
  Vec3 spot_direction{0.0f, 0.0f, -1.0f};
  float spot_exponent = 0.0f;
  float spot_cutoff = 180.0f;  // degrees; 180 = no cone
  int index = -1;  // 0..7, or -1 when not given (GL_LIGHT1..7's defaults)
};

struct Light {
  std::variant<PointLight, DirectionalLight, SpotLight, GlLight> source;
  bool enabled = true;
  // A light that stands in for an emissive surface (an area light) in the local models, which cannot
  // light with surfaces. The path tracer lights with the surface itself and leaves the proxy out, so
  // the light is not counted twice.
  bool area_proxy = false;
};

// The lights the path tracer uses: the enabled ones that are not area proxies.
std::vector<Light> lights_for_global_illumination(const std::vector<Light>& lights);

}  // namespace shadelab
