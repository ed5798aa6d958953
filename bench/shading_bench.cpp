// The shading core per point: the scalar shade_side() loop against shade_batch() (SIMD), on 4096 points
// of the benchmark torus's kind (gl model, local viewer, positional lights as in bench/scenes), with 1, 8
// and 64 lights. `per_point` is the CPU time per shaded point ("39n" = 39 ns).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "shadelab/shading/lighting.hpp"
#include "shadelab/shading/shade_batch.hpp"

namespace {

using namespace shadelab;

constexpr std::size_t kPoints = 4096;

struct Workload {
  std::vector<float> px, py, pz, nx, ny, nz, r, g, b;
  std::vector<ShadingLight> lights;
  ShadingContext context;
  SurfaceColours colours{Vec3(0.8f, 0.5f, 0.25f), Vec3(0.8f, 0.5f, 0.25f), Vec3(0.5f), Vec3(0.0f), 32.0f};

  Workload(int light_count, LightingModel model) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (std::size_t k = 0; k < kPoints; ++k) {
      Vec3 n(u(rng), u(rng) + 1.2f, u(rng) + 0.8f);  // mostly facing the lights and the eye
      n = glm::normalize(n);
      px.push_back(u(rng)), py.push_back(0.4f * u(rng)), pz.push_back(u(rng));
      nx.push_back(n.x), ny.push_back(n.y), nz.push_back(n.z);
    }
    r.resize(kPoints), g.resize(kPoints), b.resize(kPoints);
    for (int k = 0; k < light_count; ++k) {  // the benchmark scene's ring of gl lights, repeated round it
      const float theta = 3.14159265f / 3.0f + static_cast<float>(k) * 3.14159265f / 4.0f + 0.1f * static_cast<float>(k / 8);
      ShadingLight l;
      l.position = Vec4(3.0f * std::cos(theta), 2.5f, 3.0f * std::sin(theta), 1.0f);
      l.diffuse = l.specular = Vec3(0.25f, 0.15f, 0.05f);
      l.ambient = 0.05f * l.diffuse;
      lights.push_back(l);
    }
    context.model = model;
    context.lights = lights;
    context.global_ambient = Vec3(0.1f);
    context.eye = Vec3(0.0f, 2.0f, 3.0f);
    context.infinite_view = glm::normalize(context.eye);
    context.local_viewer = true;
  }
};

void set_counters(benchmark::State& state) {
  state.counters["per_point"] = benchmark::Counter(
      static_cast<double>(kPoints), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_ShadeSideLoop(benchmark::State& state) {
  Workload w(static_cast<int>(state.range(0)), static_cast<LightingModel>(state.range(1)));
  for (auto _ : state) {
    for (std::size_t k = 0; k < kPoints; ++k) {
      const Vec3 c = shade_side(w.context, Vec3(w.px[k], w.py[k], w.pz[k]), Vec3(w.nx[k], w.ny[k], w.nz[k]), w.colours);
      w.r[k] = c.r, w.g[k] = c.g, w.b[k] = c.b;
    }
    benchmark::DoNotOptimize(w.r.data());
    benchmark::ClobberMemory();
  }
  set_counters(state);
}

void BM_ShadeBatch(benchmark::State& state) {
  Workload w(static_cast<int>(state.range(0)), static_cast<LightingModel>(state.range(1)));
  state.SetLabel(shade_batch_target());
  const PointBatch points{w.px, w.py, w.pz, w.nx, w.ny, w.nz, {}};
  for (auto _ : state) {
    shade_batch(w.context, points, w.colours, ColourBatch{w.r, w.g, w.b});
    benchmark::DoNotOptimize(w.r.data());
    benchmark::ClobberMemory();
  }
  set_counters(state);
}

// range(0): lights; range(1): the LightingModel (gl = 3, phong = 1)
void lights_and_models(benchmark::internal::Benchmark* b) {
  for (const int model : {static_cast<int>(LightingModel::gl), static_cast<int>(LightingModel::phong)})
    for (const int lights : {1, 8, 64}) b->Args({lights, model});
  b->ArgNames({"lights", "model"});
}

BENCHMARK(BM_ShadeSideLoop)->Apply(lights_and_models);
BENCHMARK(BM_ShadeBatch)->Apply(lights_and_models);

}  // namespace
