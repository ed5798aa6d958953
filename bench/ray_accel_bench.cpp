// Ray accelerators side by side: Embree and the project's BVH on the benchmark torus (issue 8's
// scene: torus radii [1, 0.4], camera (0, 2, 3) → origin, fov 45, eight gl lights, cull back).
//   build/bench/shadelab_ray_accel_bench [U V] [frames]     (default 400 125 = 100k triangles, 7 frames)
// For each accelerator it reports medians over the frames of: the accelerator's build alone; the
// ray kernel alone (one primary ray per pixel at 1920×1080, culled, then a shadow ray to each of 1 or
// 8 lights from every hit, on all threads, no shading); and the whole render_ray frame (world
// flattening, build and shading included) with 1 and 8 lights and shadows on.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <vector>

#include "shadelab/core/parallel.hpp"
#include "shadelab/ray/accelerator.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/scene/primitives.hpp"

namespace {

using namespace shadelab;
using Clock = std::chrono::steady_clock;

Scene torus_scene(int u, int v, int lights) {
  Scene scene;
  scene.name = "torus";
  scene.meshes.push_back(make_torus(1.0f, 0.4f, u, v));
  Material m;
  m.front.ambient = m.front.diffuse = Vec3(0.8f, 0.5f, 0.25f);
  m.front.specular = Vec3(0.5f);
  m.front.shininess = 32.0f;
  m.back = m.front;
  scene.materials.push_back(m);
  scene.objects.push_back(Object{0, 0, Mat4(1.0f)});
  const Vec3 colours[8] = {{1, 1, 1},       {.25f, .08f, .08f}, {.08f, .25f, .08f}, {.08f, .08f, .25f},
                           {.25f, .25f, .08f}, {.25f, .08f, .25f}, {.08f, .25f, .25f}, {.25f, .15f, .05f}};
  for (int k = 0; k < lights; ++k) {
    const float theta = std::numbers::pi_v<float> / 3.0f + static_cast<float>(k) * std::numbers::pi_v<float> / 4.0f;
    GlLight light;
    light.position = Vec4(3.0f * std::cos(theta), 2.5f, 3.0f * std::sin(theta), 1.0f);
    light.ambient = 0.05f * colours[k];
    light.diffuse = light.specular = colours[k];
    scene.lights.push_back(Light{light});
  }
  scene.camera.eye = Vec3(0.0f, 2.0f, 3.0f);
  scene.camera.target = Vec3(0.0f);
  scene.camera.fov_y = 45.0f;
  scene.settings.width = 1920;
  scene.settings.height = 1080;
  scene.settings.lighting = LightingModel::gl;
  scene.settings.shading = ShadingModel::phong;
  scene.settings.backend = Backend::ray;
  scene.settings.ambient = Vec3(0.1f);
  scene.settings.local_viewer = true;
  scene.settings.cull = CullMode::back;
  scene.settings.shadows = true;
  return scene;
}

double median_ms(int frames, const std::function<void()>& work) {
  work();  // warm-up
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// One primary ray per pixel, then a shadow ray from each hit to each light: the traversal work of a
// shadowed ray-cast frame without the shading. Returns the number of hits (so nothing is optimised away).
long trace_frame(const Scene& scene, const SceneAccelerator& accel, float scale, int lights) {
  const int w = scene.settings.width, h = scene.settings.height;
  std::atomic<long> hits{0};
  parallel_for(static_cast<std::size_t>(h), 0, [&](std::size_t row) {
    long row_hits = 0;
    for (int x = 0; x < w; ++x) {
      const Ray ray = camera_ray(scene.camera, w, h, static_cast<float>(x) + 0.5f, static_cast<float>(row) + 0.5f);
      const TriangleHit hit = accel.intersect(ray, {true});
      if (!hit.found()) continue;
      ++row_hits;
      const Vec3 p = ray.at(hit.t) - (scale / 65536.0f) * ray.direction;
      for (int k = 0; k < lights; ++k) {
        const Vec3 to = Vec3(std::get<GlLight>(scene.lights[static_cast<std::size_t>(k)].source).position) - p;
        const float d = glm::length(to);
        row_hits += accel.occluded(Ray{p, to / d, 0.0f, d}) ? 1 : 0;
      }
    }
    hits += row_hits;
  });
  return hits;
}

}  // namespace

int main(int argc, char** argv) {
  const int u = argc > 2 ? std::atoi(argv[1]) : 400, v = argc > 2 ? std::atoi(argv[2]) : 125;
  const int frames = argc > 3 ? std::atoi(argv[3]) : 7;
  const Scene scene8 = torus_scene(u, v, 8), scene1 = torus_scene(u, v, 1);
  std::printf("torus %dx%d = %zu triangles, 1920x1080, %d threads, median of %d\n", u, v, scene8.triangle_count(),
              resolve_threads(0), frames);
  std::printf("%-7s %10s %12s %12s %12s %12s\n", "accel", "build ms", "rays 1L ms", "rays 8L ms", "frame 1L ms",
              "frame 8L ms");
  const WorldGeometry bvh_world = build_world_geometry(scene8, 0, Accelerator::bvh);
  std::vector<WorldTriangle> tris(bvh_world.triangle_count());
  for (std::size_t t = 0; t < tris.size(); ++t)
    tris[t] = {bvh_world.positions[bvh_world.vertex(t, 0)], bvh_world.positions[bvh_world.vertex(t, 1)],
               bvh_world.positions[bvh_world.vertex(t, 2)]};
  for (Accelerator a : {Accelerator::embree, Accelerator::bvh}) {
    if (a == Accelerator::embree && !embree_available()) continue;
    const double build = median_ms(frames, [&] { SceneAccelerator built(tris, a); });
    const SceneAccelerator accel(tris, a);
    long sink = 0;
    const double rays1 = median_ms(frames, [&] { sink += trace_frame(scene8, accel, bvh_world.scale, 1); });
    const double rays8 = median_ms(frames, [&] { sink += trace_frame(scene8, accel, bvh_world.scale, 8); });
    RenderSettings settings = scene8.settings;
    settings.accelerator = a;
    const double frame1 = median_ms(frames, [&] { sink += static_cast<long>(render_ray(scene1, settings).pixels.size()); });
    const double frame8 = median_ms(frames, [&] { sink += static_cast<long>(render_ray(scene8, settings).pixels.size()); });
    std::printf("%-7s %10.1f %12.1f %12.1f %12.1f %12.1f   (%ld)\n", std::string(to_string(a)).c_str(), build, rays1,
                rays8, frame1, frame8, sink);
  }
  return 0;
}
