// Shadow maps (settings.shadows) against the analytic shadow of a box: for each pixel that sees the
// floor, the segment from the floor point to the light meets the box or not (a slab test). Also: no
// acne on lit surfaces, no light leaking under an occluder, off by default, independent of threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "shadelab/core/transform.hpp"
#include "shadelab/raster/raster.hpp"
#include "shadelab/scene/camera.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/shading/lighting.hpp"

namespace {

using namespace shadelab;

constexpr int kWidth = 128;
constexpr int kHeight = 96;
const ShadowMapOptions kMaps{512, 512};
constexpr float kFloorHalf = 4.0f;  // the floor is 8 × 8 at y = 0

struct Box {
  Vec3 min, max;
};

// Slab test: whether o + t·d meets the box for some t in (t0, t1).
bool segment_meets_box(Vec3 o, Vec3 d, float t0, float t1, const Box& box) {
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0.0f) {
      if (o[axis] < box.min[axis] || o[axis] > box.max[axis]) return false;
      continue;
    }
    float near = (box.min[axis] - o[axis]) / d[axis], far = (box.max[axis] - o[axis]) / d[axis];
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return false;
  }
  return true;
}

Material white() {
  Material m;
  m.name = "white";
  m.front.ambient = Vec3(0.2f);
  m.front.diffuse = Vec3(0.8f);
  m.back = m.front;
  return m;
}

// An 8 × 8 floor (one quad) and an axis-aligned box `box` (a cube primitive, scaled), under `light`.
Scene box_on_floor(const Light& light, const Box& box) {
  Scene scene;
  scene.name = "box on floor";
  scene.camera.eye = Vec3(2.0f, 4.5f, 4.5f);
  scene.camera.target = Vec3(-0.8f, 0.0f, -0.6f);
  scene.camera.near = 0.5f;
  scene.camera.far = 40.0f;
  scene.materials = {white()};
  scene.meshes = {make_plane(Vec2(2.0f * kFloorHalf), 1, 1), make_cube(1.0f)};
  scene.objects = {Object{0, 0, Mat4(1.0f)},
                   Object{1, 0, translate(0.5f * (box.min + box.max)) * scale(box.max - box.min)}};
  scene.lights = {light};
  return scene;
}

RenderSettings settings_for(ShadingModel shading, bool shadows, LightingModel lighting = LightingModel::lambert) {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.lighting = lighting;
  s.shading = shading;
  s.shadows = shadows;
  return s;
}

float sum(Vec3 v) { return v.x + v.y + v.z; }

struct Comparison {
  int floor_pixels = 0;     // pixels that see the lit floor
  int analytic_shadow = 0;  // of those, in the box's analytic shadow
  int raster_shadow = 0;    // darker than halfway between lit and unlit in the render
  int mismatches = 0;
  int perimeter = 0;        // analytic shadow pixels next to a lit floor pixel
};

// Which floor pixels the light reaches past the box, analytically and in the render with shadow maps.
// `light_point`: the light's position (w = 1) or the direction toward it (w = 0).
Comparison compare_with_analytic(const Scene& scene, const Box& box, Vec4 light_point, ShadingModel shading,
                                 LightingModel lighting = LightingModel::lambert) {
  const Image lit = render_raster(scene, settings_for(shading, false, lighting), kMaps);
  const Image shadowed = render_raster(scene, settings_for(shading, true, lighting), kMaps);
  Scene unlit_scene = scene;
  for (Light& l : unlit_scene.lights) l.enabled = false;
  const Image unlit = render_raster(unlit_scene, settings_for(shading, false, lighting), kMaps);

  enum Kind : int { kOther, kLit, kShadow };
  std::vector<int> analytic(static_cast<std::size_t>(kWidth * kHeight), kOther);
  Comparison c;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Ray ray = camera_ray(scene.camera, kWidth, kHeight, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      if (!(ray.direction.y < 0.0f)) continue;
      const float t = -ray.origin.y / ray.direction.y;
      const Vec3 q = ray.at(t);
      if (std::abs(q.x) > kFloorHalf || std::abs(q.z) > kFloorHalf) continue;
      if (segment_meets_box(ray.origin, ray.direction, 0.0f, t, box)) continue;  // the box is in front
      const float lit_sum = sum(lit.at(x, y)), unlit_sum = sum(unlit.at(x, y));
      if (!(lit_sum - unlit_sum > 0.02f)) continue;  // outside a spot's cone: nothing to shadow
      const Vec3 to_light = light_point.w == 0.0f ? Vec3(light_point) : Vec3(light_point) - q;
      const float t_max = light_point.w == 0.0f ? 1.0e4f : 1.0f;
      const bool in_shadow = segment_meets_box(q, to_light, 1.0e-4f, t_max, box);
      const bool raster_dark = sum(shadowed.at(x, y)) < 0.5f * (lit_sum + unlit_sum);
      analytic[static_cast<std::size_t>(y * kWidth + x)] = in_shadow ? kShadow : kLit;
      ++c.floor_pixels;
      c.analytic_shadow += in_shadow;
      c.raster_shadow += raster_dark;
      c.mismatches += in_shadow != raster_dark;
    }
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (analytic[static_cast<std::size_t>(y * kWidth + x)] != kShadow) continue;
      bool edge = false;
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nx = x + dx, ny = y + dy;
        if (nx >= 0 && ny >= 0 && nx < kWidth && ny < kHeight && analytic[static_cast<std::size_t>(ny * kWidth + nx)] == kLit)
          edge = true;
      }
      c.perimeter += edge;
    }
  return c;
}

void expect_matches_analytic(const Comparison& c, const std::string& what) {
  std::printf("[ shadow   ] %-28s floor %5d  analytic shadow %4d  raster shadow %4d  mismatches %3d  perimeter %3d\n",
              what.c_str(), c.floor_pixels, c.analytic_shadow, c.raster_shadow, c.mismatches, c.perimeter);
  EXPECT_GT(c.analytic_shadow, 300) << what << ": the test must see a shadow";
  EXPECT_GT(c.floor_pixels - c.analytic_shadow, 1000) << what << ": and lit floor around it";
  EXPECT_LE(c.mismatches, c.perimeter / 2) << what;  // measured: 1 to 4, against perimeters of 46 to 62
}

const Box kBox{Vec3(-0.75f, 0.0f, -0.75f), Vec3(0.75f, 1.5f, 0.75f)};  // resting on the floor

TEST(ShadowMaps, PointLightCubeMapMatchesTheAnalyticShadowInEveryShadingModel) {
  const Vec3 position(1.5f, 3.0f, 1.0f);
  const Scene scene = box_on_floor(Light{PointLight{position, 2000.0f, Vec3(1.0f)}}, kBox);
  for (ShadingModel shading : {ShadingModel::phong, ShadingModel::gouraud, ShadingModel::flat})
    expect_matches_analytic(compare_with_analytic(scene, kBox, Vec4(position, 1.0f), shading),
                            "point, " + std::string(to_string(shading)));
}

TEST(ShadowMaps, GlPositionalLightAndGlFlatShadingMatchTheAnalyticShadow) {
  GlLight gl;
  gl.position = Vec4(-1.0f, 2.5f, 1.5f, 1.0f);
  gl.diffuse = gl.specular = Vec3(1.0f);
  const Scene scene = box_on_floor(Light{gl}, kBox);
  for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud})
    expect_matches_analytic(compare_with_analytic(scene, kBox, gl.position, shading, LightingModel::gl),
                            "gl positional, " + std::string(to_string(shading)));
}

TEST(ShadowMaps, DirectionalLightOrthographicMapMatchesTheAnalyticShadow) {
  const Vec3 direction(-1.2f, -0.7f, -0.5f);  // travelling; the shadow falls toward −x, −z
  const Scene scene = box_on_floor(Light{DirectionalLight{direction, Vec3(1.0f), 2.0f}}, kBox);
  expect_matches_analytic(compare_with_analytic(scene, kBox, Vec4(-glm::normalize(direction), 0.0f), ShadingModel::phong),
                          "directional, phong");
}

TEST(ShadowMaps, SpotLightsMatchTheAnalyticShadowWithOneMapAndWithACube) {
  const Vec3 position(1.8f, 3.2f, 1.2f);
  for (float cutoff : {40.0f, 75.0f}) {  // a single perspective map, then a cube (cutoff > 60°)
    SpotLight spot;
    spot.position = position;
    spot.direction = glm::normalize(Vec3(-0.8f, 0.0f, -0.6f) - position);
    spot.power = 2000.0f;
    spot.cutoff = cutoff;
    const Scene scene = box_on_floor(Light{spot}, kBox);
    expect_matches_analytic(compare_with_analytic(scene, kBox, Vec4(position, 1.0f), ShadingModel::phong),
                            "spot " + std::to_string(static_cast<int>(cutoff)) + " deg, phong");
  }
}

// How the image with shadows differs from the one without.
struct Difference {
  int compared = 0, exact = 0, close = 0;  // close: within 1/255
  float worst = 0.0f;
};

// A lit surface with nothing in front of it renders as without shadows: no acne, even at grazing light.
// The floor alone, the box alone (flat faces, each lit or not), and a sphere alone: its facets are convex,
// so they shadow nothing but themselves where they face away from the light — the terminator band,
// N·L < 0.25 on the true sphere (a facet of the 32 × 16 sphere turns up to ~11° from its vertex normals),
// where the ray back end, too, blocks the light at the facet's own plane; that band is left out.
TEST(ShadowMaps, NoAcneOnUnoccludedSurfacesEvenAtGrazingAngles) {
  const std::vector<std::pair<std::string, Light>> lights{
      {"point overhead", Light{PointLight{Vec3(0.5f, 3.0f, 0.5f), 800.0f, Vec3(1.0f)}}},
      {"point grazing", Light{PointLight{Vec3(6.0f, 0.25f, 1.0f), 3000.0f, Vec3(1.0f)}}},
      {"directional 60 deg", Light{DirectionalLight{Vec3(-0.5f, -0.9f, -0.3f), Vec3(1.0f), 2.0f}}},
      {"directional grazing 4 deg", Light{DirectionalLight{Vec3(-1.0f, -0.07f, -0.2f), Vec3(1.0f), 8.0f}}},
      {"spot grazing", Light{SpotLight{Vec3(5.0f, 0.6f, 0.0f), Vec3(-1.0f, -0.12f, 0.0f), 3000.0f, Vec3(1.0f), 40.0f, 0.0f}}}};
  const Vec3 centre(-0.8f, 1.2f, -0.6f);
  constexpr float kRadius = 1.2f;
  for (const auto& [name, light] : lights) {
    Scene floor = box_on_floor(light, kBox);
    floor.objects.pop_back();
    Scene box = box_on_floor(light, kBox);
    box.objects.erase(box.objects.begin());
    box.objects[0].transform = translate(centre) * rotate(30.0f, Vec3(0, 1, 0)) * scale(Vec3(1.8f));
    Scene sphere = floor;
    sphere.meshes[0] = make_sphere(kRadius, 32, 16);
    sphere.objects[0].transform = translate(centre);
    for (const auto& [what, scene] : {std::pair<std::string, const Scene*>{"floor", &floor}, {"box", &box}, {"sphere", &sphere}})
      for (ShadingModel shading : {ShadingModel::phong, ShadingModel::gouraud, ShadingModel::flat}) {
        const Image off = render_raster(*scene, settings_for(shading, false, LightingModel::blinn_phong), kMaps);
        const Image on = render_raster(*scene, settings_for(shading, true, LightingModel::blinn_phong), kMaps);
        Difference d;
        for (int y = 0; y < kHeight; ++y)
          for (int x = 0; x < kWidth; ++x) {
            if (what == "sphere") {  // leave out the terminator band, N·L < 0.25 where the ray meets the sphere
              const Ray ray = camera_ray(scene->camera, kWidth, kHeight, static_cast<float>(x) + 0.5f,
                                         static_cast<float>(y) + 0.5f);
              const Vec3 oc = ray.origin - centre;
              const float b = glm::dot(oc, ray.direction), disc = b * b - (glm::dot(oc, oc) - kRadius * kRadius);
              if (disc >= 0.0f) {
                const Vec3 hit = ray.at(-b - std::sqrt(disc));
                const Vec3 n = (hit - centre) / kRadius;
                const LightIncidence in = light_incidence(to_shading_light(light), hit);
                if (glm::dot(n, in.to_light) < 0.25f) continue;
              }
            }
            const float diff = max_component(glm::abs(off.at(x, y) - on.at(x, y)));
            ++d.compared;
            d.exact += diff == 0.0f;
            d.close += diff <= 1.0f / 255.0f;
            d.worst = std::max(d.worst, diff);
          }
        std::printf("[ shadow   ] no acne: %-6s %-26s %-8s exact %5d / %5d, within 1/255 %5d, worst %.4f\n",
                    what.c_str(), name.c_str(), std::string(to_string(shading)).c_str(), d.exact, d.compared, d.close,
                    d.worst);
        EXPECT_GE(d.close, 0.999 * d.compared) << what << ", " << name << ", " << to_string(shading);
      }
  }
}

// A floor wholly under a larger occluder (a one-sided quad facing the light) is dark wherever the
// analytic test says: no light leaks through or around it.
TEST(ShadowMaps, NoLightLeaksUnderALargerOccluder) {
  const Vec3 position(0.3f, 5.0f, 0.2f);
  Scene scene = box_on_floor(Light{PointLight{position, 3000.0f, Vec3(1.0f)}}, kBox);
  scene.meshes[1] = make_plane(Vec2(3.0f), 1, 1);  // facing up, toward the light
  scene.objects[1].transform = translate(Vec3(0.0f, 1.2f, 0.0f));
  const Box occluder{Vec3(-1.5f, 1.2f, -1.5f), Vec3(1.5f, 1.2f, 1.5f)};
  Scene unlit_scene = scene;
  unlit_scene.lights[0].enabled = false;
  for (ShadingModel shading : {ShadingModel::phong, ShadingModel::gouraud, ShadingModel::flat}) {
    const Image on = render_raster(scene, settings_for(shading, true), kMaps);
    const Image unlit = render_raster(unlit_scene, settings_for(shading, false), kMaps);
    int deep = 0, leaks = 0;
    for (int y = 2; y < kHeight - 2; ++y)
      for (int x = 2; x < kWidth - 2; ++x) {
        // Deep in the shadow: the floor, in the occluder's shadow, at this pixel and ±2 pixels around it.
        bool all = true;
        for (int dy = -2; dy <= 2 && all; ++dy)
          for (int dx = -2; dx <= 2 && all; ++dx) {
            const Ray ray = camera_ray(scene.camera, kWidth, kHeight, static_cast<float>(x + dx) + 0.5f,
                                       static_cast<float>(y + dy) + 0.5f);
            const float t = -ray.origin.y / ray.direction.y;
            const Vec3 q = ray.at(t);
            all = ray.direction.y < 0.0f && !segment_meets_box(ray.origin, ray.direction, 0.0f, t, occluder) &&
                  std::abs(q.x) < kFloorHalf && std::abs(q.z) < kFloorHalf &&
                  segment_meets_box(q, position - q, 1.0e-4f, 1.0f, occluder);
          }
        if (!all) continue;
        ++deep;
        leaks += max_component(glm::abs(on.at(x, y) - unlit.at(x, y))) > 1.0e-5f;  // rounding of Σ b_k·c only
      }
    std::printf("[ shadow   ] no leak: %-8s deep-shadow pixels %d, leaking %d\n", std::string(to_string(shading)).c_str(),
                deep, leaks);
    EXPECT_GT(deep, 100);
    EXPECT_EQ(leaks, 0) << to_string(shading);
  }
}

// Without settings.shadows (the default) the floor around the box is lit exactly as if the box were not
// there; with it, part of that floor is darker.
TEST(ShadowMaps, OffByDefaultAndThenTheImageIsUnchanged) {
  EXPECT_FALSE(RenderSettings{}.shadows);
  const Scene scene = box_on_floor(Light{PointLight{Vec3(1.5f, 3.0f, 1.0f), 2000.0f, Vec3(1.0f)}}, kBox);
  Scene floor_only = scene;
  floor_only.objects.pop_back();
  for (ShadingModel shading : {ShadingModel::phong, ShadingModel::gouraud, ShadingModel::flat}) {
    RenderSettings defaults;
    defaults.width = kWidth;
    defaults.height = kHeight;
    defaults.shading = shading;
    RenderSettings on = defaults;
    on.shadows = true;
    const Image by_default = render_raster(scene, defaults), floor = render_raster(floor_only, defaults);
    const Image with_shadows = render_raster(scene, on, kMaps);
    int floor_pixels = 0, unchanged = 0, darker = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const Ray ray = camera_ray(scene.camera, kWidth, kHeight, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const float t = -ray.origin.y / ray.direction.y;
        const Vec3 q = ray.at(t);
        // Pixels that see the floor clear of the box's silhouette (±1 pixel of it is left out).
        if (!(ray.direction.y < 0.0f) || std::abs(q.x) > kFloorHalf - 0.1f || std::abs(q.z) > kFloorHalf - 0.1f) continue;
        const Box grown{kBox.min - Vec3(0.1f), kBox.max + Vec3(0.1f)};
        if (segment_meets_box(ray.origin, ray.direction, 0.0f, t, grown)) continue;
        ++floor_pixels;
        unchanged += by_default.at(x, y) == floor.at(x, y);
        darker += sum(with_shadows.at(x, y)) < sum(floor.at(x, y)) - 0.01f;
      }
    EXPECT_GT(floor_pixels, 3000);
    EXPECT_EQ(unchanged, floor_pixels) << to_string(shading) << ": no shadow without settings.shadows";
    EXPECT_GT(darker, 300) << to_string(shading) << ": with settings.shadows the box casts one";
  }
}

TEST(ShadowMaps, BitForBitIdenticalWhateverTheNumberOfThreads) {
  Scene scene = make_builtin_scene("showcase");
  for (ShadingModel shading : {ShadingModel::phong, ShadingModel::gouraud, ShadingModel::flat}) {
    RenderSettings settings = settings_for(shading, true, LightingModel::blinn_phong);
    settings.width = 150;  // not a multiple of the tile size
    settings.height = 100;
    settings.threads = 1;
    const Image reference = render_raster(scene, settings, kMaps);
    for (int threads : {2, 5}) {
      settings.threads = threads;
      EXPECT_EQ(render_raster(scene, settings, kMaps).pixels, reference.pixels)
          << to_string(shading) << ", " << threads << " threads";
    }
  }
}

}  // namespace
