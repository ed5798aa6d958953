#include "shadelab/tools/bench.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "shadelab/core/parallel.hpp"
#include "shadelab/render/renderer.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"

namespace shadelab {
namespace {

// "WHAT, gl + gouraud, raster, 1 thread": the case as the table names it.
std::string case_name(const std::string& what, const RenderSettings& s) {
  const std::string threads = s.threads == 0 ? "all threads" : s.threads == 1 ? "1 thread" : std::to_string(s.threads) + " threads";
  return what + ", " + std::string(to_string(s.lighting)) + " + " + std::string(to_string(s.shading)) + ", " +
         std::string(to_string(s.backend)) + (s.shadows ? " + shadows" : "") + ", " + threads;
}

std::string torus_name(const TorusSize& size, int lights) {
  return std::string("torus ") + size.name + ", " + std::to_string(lights) + (lights == 1 ? " light" : " lights");
}

}  // namespace

Scene benchmark_torus_scene(int segments_u, int segments_v, int enabled_lights) {
  Scene scene;
  scene.name = "torus";
  scene.meshes.push_back(make_torus(1.0f, 0.4f, segments_u, segments_v));
  Material m;
  m.name = "torus";
  m.front.ambient = m.front.diffuse = Vec3(0.8f, 0.5f, 0.25f);
  m.front.specular = Vec3(0.5f);
  m.front.shininess = 32.0f;
  m.back = m.front;
  scene.materials.push_back(m);
  scene.objects.push_back(Object{0, 0, Mat4(1.0f)});
  const std::array<Vec3, 8> colours{Vec3(1.0f, 1.0f, 1.0f),    Vec3(0.25f, 0.08f, 0.08f), Vec3(0.08f, 0.25f, 0.08f),
                                    Vec3(0.08f, 0.08f, 0.25f), Vec3(0.25f, 0.25f, 0.08f), Vec3(0.25f, 0.08f, 0.25f),
                                    Vec3(0.08f, 0.25f, 0.25f), Vec3(0.25f, 0.15f, 0.05f)};
  for (int k = 0; k < 8; ++k) {
    // θk = π/3 + kπ/4, in double as the scene files write it.
    const double theta = std::acos(-1.0) / 3.0 + k * std::acos(-1.0) / 4.0;
    GlLight light;
    light.position = Vec4(static_cast<float>(3.0 * std::cos(theta)), 2.5f, static_cast<float>(3.0 * std::sin(theta)), 1.0f);
    light.ambient = 0.05f * colours[static_cast<std::size_t>(k)];
    light.diffuse = light.specular = colours[static_cast<std::size_t>(k)];
    Light l{light};
    l.enabled = k < enabled_lights;
    scene.lights.push_back(l);
  }
  scene.camera.eye = Vec3(0.0f, 2.0f, 3.0f);
  scene.camera.target = Vec3(0.0f);
  scene.camera.up = Vec3(0.0f, 1.0f, 0.0f);
  scene.camera.fov_y = 45.0f;
  scene.camera.near = 0.1f;
  scene.camera.far = 100.0f;
  RenderSettings& s = scene.settings;
  s.width = 1920;
  s.height = 1080;
  s.lighting = LightingModel::gl;
  s.shading = ShadingModel::gouraud;
  s.backend = Backend::raster;
  s.ambient = Vec3(0.1f);
  s.background = Vec3(0.0f);
  s.local_viewer = true;
  s.two_sided = false;
  s.cull = CullMode::back;
  return scene;
}

std::vector<BenchCase> standard_bench_cases(bool quick) {
  std::vector<BenchCase> cases;
  for (const std::string& name : builtin_scene_names())
    for (Backend backend : {Backend::raster, Backend::ray}) {
      Scene scene = make_builtin_scene(name);
      RenderSettings settings = scene.settings;
      settings.backend = backend;
      cases.push_back(BenchCase{case_name(name, settings), std::move(scene), settings});
    }
  const std::size_t sizes = quick ? 1 : std::size(kBenchTorusSizes);
  for (std::size_t i = 0; i < sizes; ++i) {
    const TorusSize& size = kBenchTorusSizes[i];
    for (ShadingModel shading : {ShadingModel::gouraud, ShadingModel::phong})
      for (int lights : {1, 8})
        for (int threads : {1, 0}) {
          BenchCase c{"", benchmark_torus_scene(size.segments_u, size.segments_v, lights), {}};
          c.settings = c.scene.settings;
          c.settings.shading = shading;
          c.settings.threads = threads;
          c.name = case_name(torus_name(size, lights), c.settings);
          cases.push_back(std::move(c));
        }
  }
  // Ray casting with shadow rays (Gouraud: the shading is per vertex, the rays are the work).
  for (std::size_t i = quick ? 0 : 1; i < (quick ? 1 : std::size(kBenchTorusSizes)); ++i) {
    const TorusSize& size = kBenchTorusSizes[i];
    for (int lights : {1, 8}) {
      BenchCase c{"", benchmark_torus_scene(size.segments_u, size.segments_v, lights), {}};
      c.settings = c.scene.settings;
      c.settings.backend = Backend::ray;
      c.settings.shadows = true;
      c.name = case_name(torus_name(size, lights), c.settings);
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

BenchResult run_bench_case(BenchCase c, int frames, int warmups) {
  using clock = std::chrono::steady_clock;
  const auto ms_since = [](clock::time_point start) {
    return std::chrono::duration<double, std::milli>(clock::now() - start).count();
  };
  BenchResult r;
  r.name = c.name;
  r.triangles = c.scene.triangle_count();
  r.width = c.settings.width;
  r.height = c.settings.height;
  const auto prepare_start = clock::now();
  Renderer renderer(std::move(c.scene));  // the frames' scene, not a copy of it
  renderer.prepare(c.settings);
  r.prepare_ms = ms_since(prepare_start);
  for (int i = 0; i < warmups; ++i) renderer.render(c.settings);  // page in the code and the allocator
  std::vector<double> ms;
  for (int i = 0; i < std::max(1, frames); ++i) {
    const auto start = clock::now();
    const Image image = renderer.render(c.settings);
    ms.push_back(ms_since(start));  // the image's release is not part of the frame
  }
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  r.frames = static_cast<int>(n);
  r.median_ms = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  r.min_ms = ms.front();
  r.max_ms = ms.back();
  return r;
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
}

}  // namespace shadelab
