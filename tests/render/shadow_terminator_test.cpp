// tests/render/shadow_terminator_test.cpp — shadows on smooth low-poly models, in both back ends.
//
// A sphere alone shadows nothing but itself, and the smooth surface its vertex normals describe does not
// shadow itself where it faces the light. So wherever the interpolated normal at a pixel faces the light
// (the lit side of the smooth terminator), the render with shadows must equal the one without — on a
// coarse 12 × 6 sphere, whose facets turn up to ~30° from their vertex normals, as on a fine one.
// Without the shadow-terminator offset (shading/shadow_terminator.hpp) whole facets of the coarse sphere
// near the terminator drop to the ambient level.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "shadelab/core/transform.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/camera.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/shading/lighting.hpp"
#include "support/support.hpp"

namespace {

using namespace shadelab;

constexpr int kWidth = 160, kHeight = 120;
// The lit side: N·L above this, N the interpolated normal (within ~1° of the terminator, where the
// diffuse term is ~1% of its peak, the offset surface's own deviation from the sphere may still let a
// neighbouring facet catch a grazing shadow ray).
constexpr float kTerminatorBand = 0.02f;

Scene lone_sphere(int segments, int rings, const Light& light) {
  Scene s;
  s.name = "sphere";
  s.camera.eye = Vec3(0.0f, 0.6f, 4.0f);
  s.camera.target = Vec3(0.0f);
  s.camera.fov_y = 40.0f;
  Material m;
  m.name = "white";
  m.front.ambient = Vec3(0.2f);
  m.front.diffuse = Vec3(0.8f);
  m.front.specular = Vec3(0.3f);
  m.front.shininess = 20.0f;
  m.back = m.front;
  s.materials = {m};
  s.meshes = {make_sphere(1.0f, segments, rings)};
  s.objects = {Object{0, 0, rotate(10.0f, Vec3(0, 0, 1))}};  // no vertex column straight at the light
  s.lights = {light};
  s.settings.width = kWidth;
  s.settings.height = kHeight;
  s.settings.lighting = LightingModel::blinn_phong;
  s.settings.threads = 2;
  return s;
}

// The lights "from the side": a directional light from +x, a little toward the camera, and a point light.
std::vector<std::pair<std::string, Light>> side_lights() {
  return {{"directional", Light{DirectionalLight{Vec3(-1.0f, -0.1f, -0.25f), Vec3(1.0f), 2.0f}}},
          {"point", Light{PointLight{Vec3(5.0f, 0.8f, 1.0f), 1500.0f, Vec3(1.0f)}}}};
}

Vec3 linear_to_srgb_vec(Vec3 c) { return Vec3(linear_to_srgb(c.r), linear_to_srgb(c.g), linear_to_srgb(c.b)); }

struct Darkening {
  int lit = 0;         // pixels on the lit side of the smooth terminator
  int darker = 0;      // of those, darker with shadows than without by more than 2/255 (sRGB, 8 bit)
  float worst = 0.0f;  // the most any of them is darker, in 8-bit steps
  int changed = 0;     // pixels of the sphere, lit or not, that differ by more than 2/255 either way
};

// Compares the 8-bit sRGB renders with and without shadows, pixel by pixel, on the sphere's interior
// pixels (each pixel and its 8 neighbours see the sphere: silhouettes are left out).
Darkening compare(const Scene& scene, Backend backend, ShadingModel shading) {
  RenderSettings off = scene.settings;
  off.backend = backend;
  off.shading = shading;
  RenderSettings on = off;
  on.shadows = true;
  const EncodeSettings encode{0.0f, OutputEncoding::srgb};
  const Image without = apply_encoding(render(scene, off), encode), with = apply_encoding(render(scene, on), encode);
  const WorldGeometry world = build_world_geometry(scene, 2);
  const ShadingLight light = to_shading_light(scene.lights[0]);
  auto hit_at = [&](int x, int y) {
    return world.accelerator.intersect(camera_ray(scene.camera, kWidth, kHeight, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f));
  };
  Darkening d;
  for (int y = 1; y + 1 < kHeight; ++y)
    for (int x = 1; x + 1 < kWidth; ++x) {
      bool interior = true;
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) interior = interior && hit_at(x + i, y + j).found();
      if (!interior) continue;
      const TriangleHit hit = hit_at(x, y);
      const Vec3 p = world.position_at(hit.triangle, hit.barycentric);
      const Vec3 normal = world.normal_at(hit.triangle, hit.barycentric);
      float steps = 0.0f;  // how much darker with shadows (negative: brighter), in 8-bit steps
      for (int c = 0; c < 3; ++c) {
        const float step = static_cast<float>(quantize_8bit(without.at(x, y)[c])) - static_cast<float>(quantize_8bit(with.at(x, y)[c]));
        if (std::abs(step) > std::abs(steps)) steps = step;
      }
      d.changed += std::abs(steps) > 2.0f;
      if (!(glm::dot(normal, light_incidence(light, p).to_light) > kTerminatorBand)) continue;
      ++d.lit;
      d.darker += steps > 2.0f;
      d.worst = std::max(d.worst, steps);
    }
  return d;
}

void expect_smooth_terminator(int segments, int rings, bool unchanged_everywhere) {
  for (const auto& [name, light] : side_lights()) {
    const Scene scene = lone_sphere(segments, rings, light);
    for (Backend backend : {Backend::raster, Backend::ray})
      for (ShadingModel shading : {ShadingModel::phong, ShadingModel::gouraud}) {
        const Darkening d = compare(scene, backend, shading);
        const std::string what = std::to_string(segments) + "x" + std::to_string(rings) + " sphere, " + name + ", " +
                                 std::string(to_string(backend)) + ", " + std::string(to_string(shading));
        std::printf("[ terminator ] %-40s lit %5d, darker by > 2/255 %4d, worst %3.0f/255, changed %4d\n", what.c_str(),
                    d.lit, d.darker, d.worst, d.changed);
        EXPECT_GT(d.lit, 2000) << what << ": the test must see the lit side";
        EXPECT_EQ(d.darker, 0) << what;
        if (unchanged_everywhere && shading == ShadingModel::phong) {
          EXPECT_EQ(d.changed, 0) << what;
        }
      }
  }
}

TEST(ShadowTerminator, CoarseSmoothSphereLitFromTheSideHasNoShadowedFacetsOnItsLitSide) {
  expect_smooth_terminator(12, 6, false);
}

// Both back ends start the test on the same smooth surface, so with shadows they still draw the same
// coarse sphere: the agreement bound of the unshadowed pictures (99.5% of the pixels within 1/255).
TEST(ShadowTerminator, RasterAndRayAgreeOnTheShadowedCoarseSphere) {
  for (const auto& [name, light] : side_lights()) {
    const Scene scene = lone_sphere(12, 6, light);
    for (ShadingModel shading : {ShadingModel::phong, ShadingModel::gouraud}) {
      RenderSettings settings = scene.settings;
      settings.shading = shading;
      settings.shadows = true;
      settings.backend = Backend::raster;
      const Image raster = render(scene, settings);
      settings.backend = Backend::ray;
      const Image ray = render(scene, settings);
      int close = 0;
      for (std::size_t i = 0; i < ray.pixels.size(); ++i)
        close += max_component(glm::abs(linear_to_srgb_vec(ray.pixels[i]) - linear_to_srgb_vec(raster.pixels[i]))) <= 1.0f / 255.0f;
      const double fraction = static_cast<double>(close) / static_cast<double>(ray.pixels.size());
      std::printf("[ terminator ] agreement, %-11s %-7s %.4f of the pixels within 1/255\n", name.c_str(),
                  std::string(to_string(shading)).c_str(), fraction);
      EXPECT_GE(fraction, 0.995) << name << ", " << to_string(shading);
    }
  }
}

// A fine sphere: its facets turn a few degrees at most, and with Phong shading the picture with shadows
// is the picture without, on either side of the terminator, within 2/255.
TEST(ShadowTerminator, FineSphereIsUnchangedByShadows) { expect_smooth_terminator(64, 32, true); }

}  // namespace
