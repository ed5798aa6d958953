// Render benchmarks: whole frames of the built-in scenes and of the benchmark torus, per model.
// Run: build/bench/shadelab_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"

namespace {

using namespace shadelab;

Scene torus_scene(int segments_u, int segments_v) {
  Scene scene;
  scene.meshes.push_back(make_torus(1.0f, 0.4f, segments_u, segments_v));
  Material m;
  m.front.specular = m.back.specular = Vec3(0.5f);
  m.front.shininess = m.back.shininess = 32.0f;
  scene.materials.push_back(m);
  scene.objects.push_back(Object{0, 0, Mat4(1.0f)});
  scene.lights.push_back(Light{PointLight{Vec3(2.0f, 4.0f, 3.0f), 1500.0f, Vec3(1.0f)}});
  scene.camera.eye = Vec3(0.0f, 2.0f, 3.5f);
  return scene;
}

void render_frame(benchmark::State& state, const Scene& scene, RenderSettings settings) {
  for (auto _ : state) {
    Image image = render(scene, settings);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["triangles"] = static_cast<double>(scene.triangle_count());
  state.counters["Mpixels/s"] = benchmark::Counter(static_cast<double>(settings.width) * settings.height / 1e6,
                                                   benchmark::Counter::kIsIterationInvariantRate);
}

void BM_builtin(benchmark::State& state, const char* name, ShadingModel shading) {
  const Scene scene = make_builtin_scene(name);
  RenderSettings settings = scene.settings;
  settings.shading = shading;
  render_frame(state, scene, settings);
}

void BM_torus_1080p(benchmark::State& state) {
  const int u = static_cast<int>(state.range(0));
  const Scene scene = torus_scene(u, u / 2);
  RenderSettings settings;
  settings.width = 1920;
  settings.height = 1080;
  settings.shading = static_cast<ShadingModel>(state.range(1));
  render_frame(state, scene, settings);
}

}  // namespace

BENCHMARK_CAPTURE(BM_builtin, showcase_phong, "showcase", ShadingModel::phong)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_builtin, cornell_phong, "cornell", ShadingModel::phong)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_builtin, spheres_gouraud, "spheres", ShadingModel::gouraud)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_torus_1080p)
    ->ArgsProduct({{64, 256, 1024}, {static_cast<int>(ShadingModel::gouraud), static_cast<int>(ShadingModel::phong)}})
    ->ArgNames({"segments", "shading"})
    ->Unit(benchmark::kMillisecond);
