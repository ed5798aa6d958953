// Ray accelerators side by side: Embree and the project's BVH on the benchmark torus (issue 8's
// scene: torus radii [1, 0.4], camera (0, 2, 3) → origin, fov 45, eight gl lights, cull back).
//   build/bench/shadelab_ray_accel_bench [U V [frames [embree|bvh]]]   (default 400 125 = 100k triangles, 7)
// For each accelerator it reports medians over the frames of: the accelerator's build alone; the
// ray kernel alone (one primary ray per pixel at 1920×1080, culled, then a shadow ray to each of 1 or
// 8 lights that the hit's face sees, as the ray caster casts them, on all threads, no shading); and the
// whole render_ray frame (world flattening, build and shading included) with 1 and 8 lights and
// shadows on. Each figure is wall time, with the process's CPU time (both threads) after the slash:
// on a machine shared with other work the CPU time is the steadier of the two.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "shadelab/core/parallel.hpp"
#include "shadelab/ray/accelerator.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/tools/bench.hpp"

namespace {

using namespace shadelab;
using Clock = std::chrono::steady_clock;

// The benchmark torus (tools/bench.hpp), ray-cast with Phong shading.
Scene torus_scene(int u, int v, int lights) {
  Scene scene = benchmark_torus_scene(u, v, lights);
  scene.settings.backend = Backend::ray;
  scene.settings.shading = ShadingModel::phong;
  return scene;
}

double cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1e3 * static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-3 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Medians of wall and CPU milliseconds over `frames` runs after one warm-up.
struct Timing {
  double wall = 0.0, cpu = 0.0;
};
Timing median_ms(int frames, const std::function<void()>& work) {
  work();  // warm-up
  std::vector<double> wall, cpu;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    const double c0 = cpu_ms();
    work();
    cpu.push_back(cpu_ms() - c0);
    wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

std::string show(Timing t) {
  char text[64];
  std::snprintf(text, sizeof text, "%.1f/%.0f", t.wall, t.cpu);
  return text;
}

// One primary ray per pixel, then a shadow ray from each hit to each light: the traversal work of a
// shadowed ray-cast frame without the shading. Returns the number of hits (so nothing is optimised away).
long trace_frame(const Scene& scene, const WorldGeometry& world, const SceneAccelerator& accel, int lights) {
  const int w = scene.settings.width, h = scene.settings.height;
  std::atomic<long> hits{0};
  parallel_for(static_cast<std::size_t>(h), 0, [&](std::size_t row) {
    long row_hits = 0;
    for (int x = 0; x < w; ++x) {
      const Ray ray = camera_ray(scene.camera, w, h, static_cast<float>(x) + 0.5f, static_cast<float>(row) + 0.5f);
      const TriangleHit hit = accel.intersect(ray, {true});
      if (!hit.found()) continue;
      ++row_hits;
      const Vec3 hit_point = ray.at(hit.t), ng = world.geometric_normals[hit.triangle];
      for (int k = 0; k < lights; ++k) {
        const Vec3 to = Vec3(std::get<GlLight>(scene.lights[static_cast<std::size_t>(k)].source).position) - hit_point;
        if (glm::dot(to, ng) <= 0.0f) continue;  // the face does not see the light: no shadow ray
        const Vec3 p = offset_ray_origin(hit_point, ng, to, world.scale);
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
  const std::string only = argc > 4 ? argv[4] : "";
  const Scene scene8 = torus_scene(u, v, 8), scene1 = torus_scene(u, v, 1);
  std::printf("torus %dx%d = %zu triangles, 1920x1080, %d threads, median of %d; wall ms/cpu ms\n", u, v,
              scene8.triangle_count(), resolve_threads(0), frames);
  std::printf("%-7s %14s %14s %14s %14s %14s\n", "accel", "build", "rays 1L", "rays 8L", "frame 1L", "frame 8L");
  const WorldGeometry world = build_world_geometry(scene8, 0, Accelerator::bvh);
  std::vector<WorldTriangle> tris(world.triangle_count());
  for (std::size_t t = 0; t < tris.size(); ++t)
    tris[t] = {world.positions[world.vertex(t, 0)], world.positions[world.vertex(t, 1)], world.positions[world.vertex(t, 2)]};
  for (Accelerator a : {Accelerator::embree, Accelerator::bvh}) {
    if (a == Accelerator::embree && !embree_available()) continue;
    if (!only.empty() && only != to_string(a)) continue;
    const Timing build = median_ms(frames, [&] { SceneAccelerator built(tris, a); });
    const SceneAccelerator accel(tris, a);
    long sink = 0;
    const Timing rays1 = median_ms(frames, [&] { sink += trace_frame(scene8, world, accel, 1); });
    const Timing rays8 = median_ms(frames, [&] { sink += trace_frame(scene8, world, accel, 8); });
    RenderSettings settings = scene8.settings;
    settings.accelerator = a;
    const Timing frame1 = median_ms(frames, [&] { sink += static_cast<long>(render_ray(scene1, settings).pixels.size()); });
    const Timing frame8 = median_ms(frames, [&] { sink += static_cast<long>(render_ray(scene8, settings).pixels.size()); });
    std::printf("%-7s %14s %14s %14s %14s %14s   (%ld)\n", std::string(to_string(a)).c_str(), show(build).c_str(),
                show(rays1).c_str(), show(rays8).c_str(), show(frame1).c_str(), show(frame8).c_str(), sink);
  }
  return 0;
}
