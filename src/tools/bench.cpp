#include "shadelab/tools/bench.hpp"

#include <algorithm>
#include <chrono>

#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"

namespace shadelab {
Scene benchmark_torus_scene(int segments_u, int segments_v) {
  Scene scene;
  scene.name = "torus";
  scene.meshes.push_back(make_torus(1.0f, 0.4f, segments_u, segments_v));
  Material m;
  m.front.diffuse = Vec3(0.8f, 0.6f, 0.3f);
  m.front.specular = Vec3(0.5f);
  m.front.shininess = 32.0f;
  m.back = m.front;
  scene.materials.push_back(m);
  scene.objects.push_back(Object{0, 0, Mat4(1.0f)});
  GlLight light;
  light.position = Vec4(2.0f, 4.0f, 3.0f, 1.0f);
  light.diffuse = light.specular = Vec3(1.0f);
  scene.lights.push_back(Light{light});
  scene.camera.eye = Vec3(0.0f, 2.0f, 3.2f);
  return scene;
}

std::vector<BenchCase> standard_bench_cases(bool quick) {
  std::vector<BenchCase> cases;
  for (const std::string& name : builtin_scene_names()) {
    for (Backend backend : {Backend::raster, Backend::ray}) {
      BenchCase c{name + ", 800x600, blinn-phong + phong, " + std::string(to_string(backend)),
                  make_builtin_scene(name), {}};
      c.settings = c.scene.settings;
      c.settings.backend = backend;
      cases.push_back(std::move(c));
    }
  }
  const int u = quick ? 64 : 1024;
  for (ShadingModel shading : {ShadingModel::gouraud, ShadingModel::phong}) {
    BenchCase c{"torus " + std::to_string(u * u / 2 * 2 / 1000) + "k tris, 1920x1080, gl + " +
                    std::string(to_string(shading)) + ", raster",
                benchmark_torus_scene(u, u / 2), {}};
    c.settings.width = 1920;
    c.settings.height = 1080;
    c.settings.lighting = LightingModel::gl;
    c.settings.shading = shading;
    cases.push_back(std::move(c));
  }
  return cases;
}

BenchResult run_bench_case(const BenchCase& c, int repetitions) {
  using clock = std::chrono::steady_clock;
  render(c.scene, c.settings);  // warm-up: page in the code and the allocator
  std::vector<double> ms;
  for (int i = 0; i < std::max(1, repetitions); ++i) {
    const auto start = clock::now();
    render(c.scene, c.settings);
    ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  const double median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  return BenchResult{c.name, c.scene.triangle_count(), median, ms.front(), ms.back()};
}

}  // namespace shadelab
