// src/scene/builtin_scenes.cpp — the scenes shadelab renders without any file: showcase, cornell,
// spheres.
//
// Light powers follow the radiometric models: a point light of flux Φ at distance d gives radiance
// L = (ρd/π)·cosθ·Φ/(4πd²) on a diffuse surface, so Φ ≈ L·4π²d²/ρd for the L we want (about 0.5–0.8
// on the main subjects, well exposed in sRGB). The specular lobe is on the diffuse lobe's scale
// (ρs·(N·H)^n·E/π, see shading/lighting.hpp), so shiny materials carry ρs near 1. The gl model
// reads the same lights in the same units and differs only by its clamp.
#include <array>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"

namespace shadelab {
namespace {

struct BuiltinScene {
  const char* name;
  const char* description;
  Scene (*make)();
};

// A material whose ambient reflectance is a fraction of its diffuse one (glColorMaterial's habit),
// so that the global ambient light keeps the unlit sides from going black.
std::uint32_t add_material(Scene& scene, const char* name, Vec3 diffuse, Vec3 specular, float shininess,
                           float ambient_fraction = 0.5f) {
  Material m;
  m.name = name;
  m.front.ambient = ambient_fraction * diffuse;
  m.front.diffuse = diffuse;
  m.front.specular = specular;
  m.front.shininess = shininess;
  m.back = m.front;
  scene.materials.push_back(std::move(m));
  return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

void add_object(Scene& scene, Mesh mesh, std::uint32_t material, const Mat4& transform) {
  scene.objects.push_back(Object{static_cast<std::uint32_t>(scene.meshes.size()), material, transform});
  scene.meshes.push_back(std::move(mesh));
}

void add_point_light(Scene& scene, Vec3 position, float power, Vec3 color) {
  scene.lights.push_back(Light{PointLight{position, power, color}});
}

Scene base_scene(const char* name) {
  Scene scene;
  scene.name = name;
  scene.settings.width = 800;
  scene.settings.height = 600;
  return scene;
}

// A torus standing on edge, a sphere and a turned cube on a grey floor, under a warm key, a cool fill
// and a white rim light.
Scene make_showcase() {
  Scene scene = base_scene("showcase");
  // Gold after the classic OpenGL material tables; red plastic; a satin blue; a matte floor.
  const auto gold = add_material(scene, "gold", Vec3(0.75f, 0.61f, 0.23f), Vec3(1.0f, 0.89f, 0.59f), 51.2f);
  const auto plastic = add_material(scene, "red plastic", Vec3(0.70f, 0.08f, 0.06f), Vec3(1.0f), 80.0f);
  const auto satin = add_material(scene, "blue satin", Vec3(0.15f, 0.30f, 0.70f), Vec3(0.5f), 16.0f);
  const auto floor = add_material(scene, "floor", Vec3(0.35f), Vec3(0.05f), 8.0f);

  // The floor reaches far back toward the horizon, and is finely divided so that Gouraud shading
  // still shows the lights' falloff on it.
  add_object(scene, make_plane(Vec2(30.0f), 40, 40), floor, Mat4(1.0f));
  add_object(scene, make_torus(0.8f, 0.3f, 64, 32), gold,
             translate(Vec3(-2.0f, 1.1f, -0.4f)) * rotate(30.0f, Vec3(0, 1, 0)) * rotate(90.0f, Vec3(1, 0, 0)));
  add_object(scene, make_sphere(0.8f, 64, 32), plastic, translate(Vec3(0.0f, 0.8f, 0.6f)));
  add_object(scene, make_cube(1.2f), satin, translate(Vec3(2.0f, 0.6f, -0.2f)) * rotate(30.0f, Vec3(0, 1, 0)));

  // d² to the sphere ≈ 38, 27, 43 m²: radiance ≈ 0.6 (key), 0.2 (fill), 0.3 (rim) on ρd = 0.7, and
  // highlights (ρs·E) well over 1.
  add_point_light(scene, Vec3(-3.0f, 5.0f, 4.0f), 1300.0f, Vec3(1.0f, 0.95f, 0.88f));
  add_point_light(scene, Vec3(4.0f, 3.0f, 3.0f), 330.0f, Vec3(0.75f, 0.85f, 1.0f));
  add_point_light(scene, Vec3(1.0f, 4.0f, -5.0f), 700.0f, Vec3(1.0f));

  scene.settings.background = Vec3(0.02f, 0.025f, 0.035f);
  scene.camera.eye = Vec3(0.0f, 3.2f, 7.5f);
  scene.camera.target = Vec3(0.0f, 0.7f, 0.0f);
  scene.camera.fov_y = 45.0f;
  scene.camera.near = 0.5f;
  scene.camera.far = 60.0f;
  return scene;
}

// The Cornell box, 2 m on a side, open toward +Z: white floor, ceiling and back wall, a red left and a
// green right wall, a short and a tall block, lit by an emissive ceiling panel (and, for the local
// models, a spot light with the panel's far field standing in for it).
Scene make_cornell() {
  Scene scene = base_scene("cornell");
  // The reflectances of the measured Cornell box.
  const auto white = add_material(scene, "white", Vec3(0.73f), Vec3(0.0f), 0.0f);
  const auto red = add_material(scene, "red", Vec3(0.63f, 0.065f, 0.05f), Vec3(0.0f), 0.0f);
  const auto green = add_material(scene, "green", Vec3(0.14f, 0.45f, 0.091f), Vec3(0.0f), 0.0f);
  const auto block = add_material(scene, "block", Vec3(0.73f), Vec3(0.1f), 12.0f);

  // The walls are planes (normal +Y) turned to face the inside; divided for Gouraud shading.
  const Mesh wall = make_plane(Vec2(2.0f), 8, 8);
  add_object(scene, wall, white, Mat4(1.0f));                                                             // floor
  add_object(scene, wall, white, translate(Vec3(0, 2, 0)) * rotate(180.0f, Vec3(1, 0, 0)));               // ceiling
  add_object(scene, wall, white, translate(Vec3(0, 1, -1)) * rotate(90.0f, Vec3(1, 0, 0)));               // back
  add_object(scene, wall, red, translate(Vec3(-1, 1, 0)) * rotate(-90.0f, Vec3(0, 0, 1)));                // left
  add_object(scene, wall, green, translate(Vec3(1, 1, 0)) * rotate(90.0f, Vec3(0, 0, 1)));                // right
  add_object(scene, make_cube(1.0f), block,
             translate(Vec3(0.35f, 0.3f, 0.35f)) * rotate(-17.0f, Vec3(0, 1, 0)) * scale(Vec3(0.6f)));     // short
  add_object(scene, make_cube(1.0f), block,
             translate(Vec3(-0.35f, 0.6f, -0.3f)) * rotate(17.0f, Vec3(0, 1, 0)) * scale(Vec3(0.6f, 1.2f, 0.6f)));  // tall

  // The ceiling light is a Lambertian panel 2 cm under the ceiling, radiance Le over A = 0.25 m²: its
  // intensity is I(θ) = Le·A·cosθ. The local models cannot light with a surface, so a spot light of
  // exactly that far field (cutoff 90°, exponent 1, I0 = Φ/4π = Le·A) stands in for it; the path
  // tracer lights with the panel and leaves the proxy out. Φ = 80 W gives ≈ 0.4 on the floor's centre.
  const Vec3 light_color(1.0f, 0.92f, 0.8f);
  constexpr float kPower = 80.0f;
  constexpr float kPanelArea = 0.25f;
  Material panel;
  panel.name = "light";
  panel.front.ambient = Vec3(0.0f);
  panel.front.diffuse = Vec3(0.0f);
  panel.front.emission = light_color * (kPower / (4.0f * kPi * kPanelArea));
  panel.back = panel.front;
  scene.materials.push_back(panel);
  add_object(scene, make_plane(Vec2(0.5f)), static_cast<std::uint32_t>(scene.materials.size() - 1),
             translate(Vec3(0.0f, 1.98f, 0.0f)) * rotate(180.0f, Vec3(1, 0, 0)));
  Light proxy{SpotLight{Vec3(0.0f, 1.97f, 0.0f), Vec3(0.0f, -1.0f, 0.0f), kPower, light_color, 90.0f, 1.0f}};
  proxy.area_proxy = true;
  scene.lights.push_back(proxy);

  // Looking in through the open front; the opening (2 m, 2.9 m away) just fills the height.
  scene.camera.eye = Vec3(0.0f, 1.0f, 3.9f);
  scene.camera.target = Vec3(0.0f, 1.0f, 0.0f);
  scene.camera.fov_y = 39.5f;
  scene.camera.near = 0.5f;
  scene.camera.far = 10.0f;
  return scene;
}

// Two rows of six spheres of rising shininess: coarse (12 × 6) on top, fine (96 × 48) below, so that
// Gouraud shading's missed and smeared highlights show against Phong shading's.
Scene make_spheres() {
  Scene scene = base_scene("spheres");
  constexpr std::array<float, 6> kShininess{5.0f, 10.0f, 25.0f, 50.0f, 100.0f, 200.0f};
  for (std::size_t i = 0; i < kShininess.size(); ++i) {
    const std::string name = fmt::format("shininess {}", kShininess[i]);
    const auto material = add_material(scene, name.c_str(), Vec3(0.1f, 0.25f, 0.7f), Vec3(1.0f), kShininess[i], 0.4f);
    const float x = -2.5f + static_cast<float>(i);
    add_object(scene, make_sphere(0.4f, 12, 6), material, translate(Vec3(x, 0.55f, 0.0f)));
    add_object(scene, make_sphere(0.4f, 96, 48), material, translate(Vec3(x, -0.55f, 0.0f)));
  }
  // d² ≈ 34 m² to the rows, E/π ≈ 0.97: radiance ≈ 0.68 in the blue channel (ρd = 0.7), highlights add ρs·E/π ≈ 1.
  add_point_light(scene, Vec3(0.0f, 3.0f, 5.0f), 1300.0f, Vec3(1.0f));

  scene.camera.eye = Vec3(0.0f, 0.3f, 6.6f);
  scene.camera.target = Vec3(0.0f, 0.0f, 0.0f);
  scene.camera.fov_y = 40.0f;
  scene.camera.near = 0.5f;
  scene.camera.far = 20.0f;
  return scene;
}

constexpr std::array<BuiltinScene, 3> kBuiltins{{
    {"showcase", "a gold torus, a red sphere and a blue cube on a floor, under three coloured lights", make_showcase},
    {"cornell", "the Cornell box: red and green walls, two blocks, a light under an emissive ceiling panel",
     make_cornell},
    {"spheres", "two rows of spheres of rising shininess, coarse and fine, to compare Gouraud and Phong",
     make_spheres},
}};

const BuiltinScene* find_builtin(const std::string& name) {
  for (const BuiltinScene& b : kBuiltins)
    if (name == b.name) return &b;
  return nullptr;
}

std::string builtin_list() {
  std::string s;
  for (const BuiltinScene& b : kBuiltins) s += (s.empty() ? "" : ", ") + std::string(b.name);
  return s;
}

[[noreturn]] void unknown_builtin(const std::string& name) {
  throw InputError(name, "", "unknown built-in scene (expected one of " + builtin_list() + ")");
}

}  // namespace

std::vector<std::string> builtin_scene_names() {
  std::vector<std::string> names;
  for (const BuiltinScene& b : kBuiltins) names.emplace_back(b.name);
  return names;
}

std::string builtin_scene_description(const std::string& name) {
  if (const BuiltinScene* b = find_builtin(name)) return b->description;
  unknown_builtin(name);
}

bool is_builtin_scene(const std::string& name) { return find_builtin(name) != nullptr; }

Scene make_builtin_scene(const std::string& name) {
  if (const BuiltinScene* b = find_builtin(name)) return b->make();
  unknown_builtin(name);
}

}  // namespace shadelab
