// Stage micro-benchmarks: the hot parts of the two back ends, each alone, on the benchmark torus
// (tools/bench.hpp) at 1920×1080, on one thread unless the name says otherwise.
//   raster: the vertex stage (Gouraud: shade() per vertex; Phong: transforms only), triangle setup
//           (assembly, culling, clipping, edge functions and planes), small triangles (half squares of
//           1–3 pixels a side: ½–4½ pixels each) and large ones (two per full screen) through draw().
//   ray:    the BVH build of each accelerator at 100k and 1M triangles (all threads, as a frame builds
//           it; timed by the wall clock, as the CPU column counts the calling thread only), primary rays
//           (the nearest hit, back faces culled; every fourth pixel each way) and shadow rays (any hit,
//           toward light 0 from each primary hit whose face sees it), per ray, on one thread.
// Run: build/bench/shadelab_stages_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "shadelab/raster/pipeline.hpp"
#include "shadelab/raster/shaders.hpp"
#include "shadelab/ray/accelerator.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/tools/bench.hpp"

namespace {

using namespace shadelab;

constexpr int kWidth = 1920, kHeight = 1080;

// The torus of `triangles` (10k, 100k or 1M), built once per size.
const TorusSize& torus_size(std::int64_t triangles) {
  for (const TorusSize& s : kBenchTorusSizes)
    if (2 * s.segments_u * s.segments_v == triangles) return s;
  return kBenchTorusSizes[0];
}

const Scene& torus(std::int64_t triangles) {
  static std::map<std::int64_t, Scene> scenes;
  auto it = scenes.find(triangles);
  if (it == scenes.end()) {
    const TorusSize& s = torus_size(triangles);
    it = scenes.emplace(triangles, benchmark_torus_scene(s.segments_u, s.segments_v, 8)).first;
  }
  return it->second;
}

// The uniforms of the torus's one object at 1920×1080, with its eight lights.
struct TorusRaster {
  const Scene& scene;
  std::vector<ShadingLight> lights;
  ShadingContext context;
  ObjectUniforms uniforms;
  MeshView mesh;

  explicit TorusRaster(std::int64_t triangles)
      : scene(torus(triangles)), lights(prepare_lights(scene.lights)),
        context(make_shading_context(scene, scene.settings, lights)),
        uniforms(make_object_uniforms(scene.camera.projection(static_cast<float>(kWidth) / kHeight) * scene.camera.view(),
                                      Mat4(1.0f), context, scene.materials[0])),
        mesh(view_of(scene.meshes[0])) {}
};

// Gouraud as it was before vertex_batch(): vertex() once per vertex (shade() twice per vertex, scalar).
struct GouraudOneVertexAtATime {
  static constexpr int varying_count = 6;
  GouraudShader gouraud;
  Vec4 vertex(const VertexInput& in, Varyings<6>& out) const { return gouraud.vertex(in, out); }
  Vec3 fragment(const Varyings<6>& in, const FragmentContext& ctx) const { return gouraud.fragment(in, ctx); }
};

template <class S>
void BM_vertex_stage(benchmark::State& state) {
  const TorusRaster torus(state.range(0));
  const S shader{torus.uniforms};
  for (auto _ : state) {
    ShadedVertices<S> shaded = vertex_stage(shader, torus.mesh, 1);
    benchmark::DoNotOptimize(shaded);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(torus.mesh.vertex_count()));
}

// Stages 2–5 for every triangle of the torus (about half are back faces, culled before setup).
void BM_triangle_setup(benchmark::State& state) {
  const TorusRaster torus(state.range(0));
  const GouraudShader shader{torus.uniforms};
  const ShadedVertices<GouraudShader> shaded = vertex_stage(shader, torus.mesh, 1);
  const Viewport viewport{kWidth, kHeight};
  DrawOptions options;
  options.cull = CullMode::back;
  TriangleChunk<GouraudShader> chunk;
  std::size_t set_up = 0;
  for (auto _ : state) {
    chunk.clear();
    for (std::size_t t = 0; t < torus.mesh.triangle_count(); ++t) {
      if (chunk.setups.size() >= kTriangleChunk) {
        set_up += chunk.setups.size();
        chunk.clear();
      }
      setup_triangle_pieces(shader, shaded, torus.mesh, t, viewport, options, chunk);
    }
    set_up += chunk.setups.size();
    benchmark::DoNotOptimize(chunk.setups.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(torus.mesh.triangle_count()));
  state.counters["set up/frame"] = static_cast<double>(set_up) / static_cast<double>(state.iterations());
}

// Screen-space positions already in NDC (w = 1), a colour interpolated across each triangle.
struct ColourShader {
  static constexpr int varying_count = 3;
  Vec4 vertex(const VertexInput& in, Varyings<3>& out) const {
    out.set(0, in.normal);  // the "normal" attribute carries the colour
    return Vec4(in.position, 1.0f);
  }
  Vec3 fragment(const Varyings<3>& in, const FragmentContext&) const { return in.vec3(0); }
};

// A grid of right triangles, two per cell_x × cell_y-pixel rectangle, over a `width` × `height` screen, in NDC.
Mesh triangle_grid(int width, int height, int cell_x, int cell_y) {
  Mesh mesh;
  const auto ndc = [&](int x, int y) {
    return Vec3(2.0f * static_cast<float>(x) / static_cast<float>(width) - 1.0f,
                1.0f - 2.0f * static_cast<float>(y) / static_cast<float>(height), 0.5f);
  };
  for (int y = 0; y + cell_y <= height; y += cell_y)
    for (int x = 0; x + cell_x <= width; x += cell_x) {
      const auto first = static_cast<std::uint32_t>(mesh.positions.size());
      for (const auto& [dx, dy] : {std::pair{0, 0}, std::pair{cell_x, 0}, std::pair{0, cell_y}, std::pair{cell_x, cell_y}}) {
        mesh.positions.push_back(ndc(x + dx, y + dy));
        mesh.normals.push_back(Vec3(static_cast<float>(x) / static_cast<float>(width),
                                    static_cast<float>(y) / static_cast<float>(height), 0.5f));
      }
      for (std::uint32_t i : {0u, 2u, 1u, 1u, 2u, 3u}) mesh.indices.push_back(first + i);
    }
  mesh.uvs.assign(mesh.positions.size(), Vec2(0.0f));
  return mesh;
}

void draw_triangles(benchmark::State& state, int cell_x, int cell_y, int width, int height) {
  const Mesh mesh = triangle_grid(width, height, cell_x, cell_y);
  RenderTarget target(width, height);
  DrawOptions options;
  options.threads = 1;
  for (auto _ : state) {
    target.clear(Vec3(0.0f));
    draw(ColourShader{}, view_of(mesh), target, options);
    benchmark::DoNotOptimize(target.colour.pixels.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh.triangle_count()));
  state.counters["pixels/tri"] = static_cast<double>(cell_x) * cell_y / 2.0;
  state.counters["Mpixels/s"] = benchmark::Counter(static_cast<double>(width) * height / 1e6,
                                                   benchmark::Counter::kIsIterationInvariantRate);
}

// 1–3 pixels a side: the triangles of a million-triangle mesh on a 1080p screen.
// Drawn over a 480 × 270 screen (a quarter of 1080p a side), so one frame is a few hundred thousand.
void BM_small_triangles(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  draw_triangles(state, side, side, 480, 270);
}
// Two triangles covering the whole 1920×1080 screen: the fill rate.
void BM_large_triangles(benchmark::State& state) { draw_triangles(state, kWidth, kHeight, kWidth, kHeight); }

// The world-space triangles of the torus, and accelerators built once per size and kind.
const std::vector<WorldTriangle>& world_triangles(std::int64_t triangles) {
  static std::map<std::int64_t, std::vector<WorldTriangle>> cache;
  auto it = cache.find(triangles);
  if (it == cache.end()) {
    const WorldGeometry world = build_world_geometry(torus(triangles), 0, Accelerator::bvh);
    std::vector<WorldTriangle> tris(world.triangle_count());
    for (std::size_t t = 0; t < tris.size(); ++t)
      tris[t] = {world.positions[world.vertex(t, 0)], world.positions[world.vertex(t, 1)], world.positions[world.vertex(t, 2)]};
    it = cache.emplace(triangles, std::move(tris)).first;
  }
  return it->second;
}

bool skip_unbuilt(benchmark::State& state, Accelerator a) {
  if (a == Accelerator::embree && !embree_available()) {
    state.SkipWithError("Embree is not built in");
    return true;
  }
  return false;
}

void BM_build(benchmark::State& state, Accelerator a) {
  if (skip_unbuilt(state, a)) return;
  const std::vector<WorldTriangle>& tris = world_triangles(state.range(0));
  for (auto _ : state) {
    SceneAccelerator accel(tris, a, 0);
    benchmark::DoNotOptimize(accel);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(tris.size()));
}

// Every fourth pixel's camera ray in each direction (480 × 270 rays over the 1920×1080 frame).
std::vector<Ray> primary_rays(const Scene& scene) {
  std::vector<Ray> rays;
  for (int y = 0; y < kHeight; y += 4)
    for (int x = 0; x < kWidth; x += 4)
      rays.push_back(camera_ray(scene.camera, kWidth, kHeight, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f));
  return rays;
}

void BM_primary_rays(benchmark::State& state, Accelerator a) {
  if (skip_unbuilt(state, a)) return;
  const SceneAccelerator accel(world_triangles(state.range(0)), a, 0);
  const std::vector<Ray> rays = primary_rays(torus(state.range(0)));
  std::int64_t hits = 0;
  for (auto _ : state)
    for (const Ray& ray : rays) hits += accel.intersect(ray, {true}).found() ? 1 : 0;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays.size()));
  state.counters["hit fraction"] = static_cast<double>(hits) / static_cast<double>(state.iterations() * rays.size());
}

// From each primary hit whose face sees light 0, the shadow ray to it (as the ray caster casts them).
void BM_shadow_rays(benchmark::State& state, Accelerator a) {
  if (skip_unbuilt(state, a)) return;
  const Scene& scene = torus(state.range(0));
  const WorldGeometry world = build_world_geometry(scene, 0, a);
  const Vec3 light = Vec3(std::get<GlLight>(scene.lights[0].source).position);
  std::vector<Ray> shadow;
  for (const Ray& ray : primary_rays(scene)) {
    const TriangleHit hit = world.accelerator.intersect(ray, {true});
    if (!hit.found()) continue;
    const Vec3 p = ray.at(hit.t), ng = world.geometric_normals[hit.triangle], to = light - p;
    if (glm::dot(to, ng) <= 0.0f) continue;
    const float d = glm::length(to);
    shadow.push_back(Ray{offset_ray_origin(p, ng, to, world.scale), to / d, 0.0f, d});
  }
  std::int64_t blocked = 0;
  for (auto _ : state)
    for (const Ray& ray : shadow) blocked += world.accelerator.occluded(ray) ? 1 : 0;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(shadow.size()));
  state.counters["occluded fraction"] =
      static_cast<double>(blocked) / static_cast<double>(state.iterations() * shadow.size());
}

}  // namespace

BENCHMARK(BM_vertex_stage<GouraudShader>)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_vertex_stage<GouraudOneVertexAtATime>)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_vertex_stage<PhongShader>)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_triangle_setup)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_small_triangles)->DenseRange(1, 3)->ArgName("side")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_large_triangles)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_build, embree, Accelerator::embree)->Arg(100'000)->Arg(1'000'000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_build, bvh, Accelerator::bvh)->Arg(100'000)->Arg(1'000'000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_primary_rays, embree, Accelerator::embree)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_primary_rays, bvh, Accelerator::bvh)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_shadow_rays, embree, Accelerator::embree)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_shadow_rays, bvh, Accelerator::bvh)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
