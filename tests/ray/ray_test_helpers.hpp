// tests/ray/ray_test_helpers.hpp — small scenes and image checks shared by the ray back end's tests.
//
// Owns: test-only scene builders and image comparisons. Must not touch: library code.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include "shadelab/core/transform.hpp"
#include "shadelab/image/image.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/scene/camera.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/scene/scene.hpp"
#include "support/support.hpp"

namespace shadelab::ray_test {

// A scene with no objects: a camera, the settings of a small image, ambient 0, linear output.
inline Scene small_scene(int width = 64, int height = 48) {
  Scene s;
  s.name = "test";
  s.settings.width = width;
  s.settings.height = height;
  s.settings.ambient = Vec3(0.0f);
  s.settings.output = OutputEncoding::linear;
  s.settings.threads = 2;
  return s;
}

inline std::uint32_t add_material(Scene& s, Vec3 diffuse, Vec3 specular = Vec3(0.0f), float shininess = 1.0f,
                                  Vec3 emission = Vec3(0.0f), Vec3 ambient = Vec3(0.0f)) {
  Material m;
  m.name = "material ";  // (appending, not "m" + to_string: GCC 12 warns falsely on that at -O3)
  m.name += std::to_string(s.materials.size());
  m.front.ambient = ambient;
  m.front.diffuse = diffuse;
  m.front.specular = specular;
  m.front.shininess = shininess;
  m.front.emission = emission;
  m.back = m.front;
  s.materials.push_back(m);
  return static_cast<std::uint32_t>(s.materials.size() - 1);
}

inline void add_object(Scene& s, Mesh mesh, std::uint32_t material, const Mat4& transform = Mat4(1.0f)) {
  s.objects.push_back(Object{static_cast<std::uint32_t>(s.meshes.size()), material, transform});
  s.meshes.push_back(std::move(mesh));
}

inline void add_point_light(Scene& s, Vec3 position, float power, Vec3 color = Vec3(1.0f)) {
  s.lights.push_back(Light{PointLight{position, power, color}});
}

// Writes `image` (sRGB PNG) into the test's output folder so a person can look at it.
inline std::string save(const Image& image, const std::filesystem::path& dir, const std::string& name) {
  const std::string path = (dir / (name + ".png")).string();
  write_image(path, image);
  return path;
}

// Per pixel, whether its centre ray meets its triangle on an edge (a barycentric within 1e-6 of 0):
// there two triangles tie, either is a right answer, and with flat shading their colours differ.
inline std::vector<char> pixel_centres_on_edges(const Scene& scene, const RenderSettings& settings) {
  const WorldGeometry world = build_world_geometry(scene, settings.threads, Accelerator::bvh);
  std::vector<char> on_edge;
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x) {
      const Ray r = camera_ray(scene.camera, settings.width, settings.height, x + 0.5f, y + 0.5f);
      const TriangleHit hit = world.accelerator.intersect(r, {settings.cull == CullMode::back});
      on_edge.push_back(hit.found() && glm::min(hit.barycentric.x, glm::min(hit.barycentric.y, hit.barycentric.z)) <= 1e-6f);
    }
  return on_edge;
}

inline bool identical(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Vec3)) == 0;
}

}  // namespace shadelab::ray_test
