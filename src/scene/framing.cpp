// src/scene/framing.cpp — a camera and lights for a scene nobody set up: frame_camera and
// scene_from_model (a model file dropped on the renderer, lit by its own lights at a visible exposure,
// or by a three-point rig when it brings none).
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include <fmt/format.h>

#include "shadelab/core/transform.hpp"
#include "shadelab/scene/load.hpp"

namespace shadelab {
namespace {

// The three-quarter view: from the front-right, a little above.
constexpr double kAzimuthDegrees = 35.0;
constexpr double kElevationDegrees = 25.0;
// How much of the picture the bounding sphere's silhouette may fill (a small margin around it).
constexpr double kMargin = 1.08;

struct Sphere {
  DVec3 center{0.0};
  double radius = 0.0;
};

// The world bounds' centre and the farthest vertex from it: tighter than the box's half-diagonal.
Sphere world_bounding_sphere(const Scene& scene) {
  const Bounds box = scene.bounds();
  Sphere s;
  if (box.empty()) return s;
  s.center = DVec3(box.center());
  for (const Object& o : scene.objects)
    for (const Vec3& p : scene.meshes[o.mesh].positions)
      s.radius = std::max(s.radius, glm::length(DVec3(transform_point(o.transform, p)) - s.center));
  return s;
}

// A point light whose power gives radiance `radiance` on a white-ish (ρd = 0.8) surface it faces at
// distance d: from L = (ρd/π)·Φ/(4πd²), Φ = L·4π²d²/ρd.
PointLight rig_light(DVec3 position, DVec3 subject, double radiance, Vec3 color) {
  constexpr double kAlbedo = 0.8;
  const double d2 = glm::dot(position - subject, position - subject);
  return PointLight{Vec3(position), static_cast<float>(radiance * 4.0 * kPiD * kPiD * d2 / kAlbedo), color};
}

}  // namespace

void frame_camera(Scene& scene) {
  const Sphere sphere = world_bounding_sphere(scene);
  if (scene.objects.empty() || !std::isfinite(sphere.radius)) return;  // nothing to frame
  const double radius = sphere.radius > 0.0 ? sphere.radius : 1.0;      // a single point: any scale

  // The sphere fits where its angular radius is below the smaller of the two half-angles of view.
  Camera& camera = scene.camera;
  const double aspect = static_cast<double>(scene.settings.width) / scene.settings.height;
  const double half_v = 0.5 * static_cast<double>(radians(camera.fov_y));
  const double half_h = std::atan(std::tan(half_v) * aspect);
  const double distance = kMargin * radius / std::sin(std::min(half_v, half_h));

  const double az = kAzimuthDegrees * kPiD / 180.0, el = kElevationDegrees * kPiD / 180.0;
  const DVec3 toward_eye(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  camera.eye = Vec3(sphere.center + distance * toward_eye);
  camera.target = Vec3(sphere.center);
  camera.up = Vec3(0.0f, 1.0f, 0.0f);
  // Depth precision wants near as far out as the nearest geometry allows.
  camera.near = static_cast<float>(std::max(0.5 * (distance - radius), 1e-3 * distance));
  camera.far = static_cast<float>(distance + 2.0 * radius);
}

namespace {

// The radiance the default rig's key light gives; a file's lights are scaled to about this.
constexpr double kTargetRadiance = 0.75;

// Radiance on a ρd = 0.8 surface at the model's centre facing each light, summed: L = (ρd/π)·E.
double estimated_radiance(const std::vector<Light>& lights, const Sphere& sphere) {
  constexpr double kAlbedo = 0.8;
  double irradiance = 0.0;
  for (const Light& light : lights) {
    if (!light.enabled) continue;
    if (const auto* d = std::get_if<DirectionalLight>(&light.source)) {
      irradiance += d->intensity * max_component(d->color);
      continue;
    }
    DVec3 position;
    double intensity = 0.0;  // I = Φ/4π
    if (const auto* p = std::get_if<PointLight>(&light.source)) {
      position = DVec3(p->position);
      intensity = p->power * max_component(p->color) / (4.0 * kPiD);
    } else if (const auto* sp = std::get_if<SpotLight>(&light.source)) {
      position = DVec3(sp->position);
      const DVec3 to_center = sphere.center - position;
      const double len = glm::length(to_center);
      // A spot that misses the model's centre still lights its side: count it when the model is in the cone.
      const double cos_angle = len > 0.0 ? glm::dot(to_center / len, glm::normalize(DVec3(sp->direction))) : 1.0;
      const double cone = std::cos(std::min(90.0, sp->cutoff + std::asin(std::min(1.0, sphere.radius / std::max(len, 1e-30))) * 180.0 / kPiD) * kPiD / 180.0);
      if (cos_angle >= cone) intensity = sp->power * max_component(sp->color) / (4.0 * kPiD);
    } else {
      continue;  // GL lights do not come from model files
    }
    const double d = std::max(glm::length(position - sphere.center), 0.5 * sphere.radius);
    irradiance += intensity / (d * d);
  }
  return kAlbedo / kPiD * irradiance;
}

void scale_light(Light& light, float k) {
  std::visit([k](auto& s) {
    using T = std::decay_t<decltype(s)>;
    if constexpr (std::is_same_v<T, PointLight> || std::is_same_v<T, SpotLight>) s.power *= k;
    else if constexpr (std::is_same_v<T, DirectionalLight>) s.intensity *= k;
  }, light.source);
}

void add_default_rig(Scene& scene, const Sphere& sphere) {
  // A three-point rig in the camera's frame: a warm key above-left of the camera, a cool dim fill
  // from the right, a rim from behind to separate the silhouette. Powers scale with distance², so
  // the exposure is the same for a model in millimetres or in kilometres.
  const double radius = sphere.radius > 0.0 ? sphere.radius : 1.0;
  const DVec3 eye(scene.camera.eye), center = sphere.center;
  const DVec3 back = glm::normalize(eye - center);
  const DVec3 right = glm::normalize(glm::cross(DVec3(0.0, 1.0, 0.0), back));
  const DVec3 up = glm::cross(back, right);
  const double d = 3.0 * radius;
  auto at = [&](double r, double u, double b) { return center + d * glm::normalize(r * right + u * up + b * back); };
  scene.lights.push_back(Light{rig_light(at(-0.7, 0.8, 0.9), center, 0.75, Vec3(1.0f, 0.96f, 0.9f))});
  scene.lights.push_back(Light{rig_light(at(1.0, 0.1, 0.6), center, 0.22, Vec3(0.85f, 0.9f, 1.0f))});
  scene.lights.push_back(Light{rig_light(at(0.3, 0.9, -1.0), center, 0.45, Vec3(1.0f))});
}

}  // namespace

void light_model_scene(Scene& scene, std::vector<Light> file_lights) {
  const Sphere sphere = world_bounding_sphere(scene);
  if (file_lights.empty()) {
    add_default_rig(scene, sphere);
    return;
  }
  // Model files disagree about light units (KHR_lights_punctual's candela and lux, exporters' watts):
  // keep the file's lights, but bring a model they would leave black or blown out to a visible exposure.
  const double radiance = estimated_radiance(file_lights, sphere);
  if (!(radiance > 1e-12) || !std::isfinite(radiance)) {
    scene.warnings.push_back(scene.name + ": the file's lights do not reach the model; using the default lights instead");
    add_default_rig(scene, sphere);
    return;
  }
  if (radiance < kTargetRadiance / 8.0 || radiance > kTargetRadiance * 8.0) {
    const auto k = static_cast<float>(kTargetRadiance / radiance);
    for (Light& light : file_lights) scale_light(light, k);
    scene.warnings.push_back(fmt::format("{}: the file's {} lights would give radiance {:.3g} on the model; scaled by {:.3g} to expose it",
                                         scene.name, file_lights.size(), radiance, k));
  }
  for (Light& light : file_lights) scene.lights.push_back(std::move(light));
}

Scene scene_from_model(const std::string& path) {
  ModelData model = load_model(path);
  Scene scene;
  scene.name = path;
  scene.materials = std::move(model.materials);
  scene.warnings = std::move(model.warnings);
  // The model is always framed: a file's own cameras often look at a part of it, or at nothing
  // (they are in ModelData::cameras, and `shadelab info` lists them).
  scene.settings.two_sided = model.two_sided;
  const Mat4 placement = model.z_up ? rotate(-90.0f, Vec3(1.0f, 0.0f, 0.0f)) : Mat4(1.0f);  // +Z up -> +Y up
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    scene.objects.push_back(Object{static_cast<std::uint32_t>(scene.meshes.size()), model.mesh_materials[i], placement});
    scene.meshes.push_back(std::move(model.meshes[i]));
  }
  frame_camera(scene);
  light_model_scene(scene, std::move(model.lights));
  return scene;
}

}  // namespace shadelab
