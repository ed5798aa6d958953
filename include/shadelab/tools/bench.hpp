// shadelab/tools/bench.hpp — `shadelab bench`: frames timed the way a user meets them.
//
// A case is a scene and its settings. It is prepared once (a Renderer: mesh completion, textures,
// world geometry and BVH for rays, shadow maps), then rendered after warm-up frames, and each frame's
// wall time is kept: the median is the figure (one slow frame on a busy machine does not decide it),
// the fastest and slowest come with it. bench/ holds the Google Benchmark programs and the side-by-side
// comparison with Mesa's llvmpipe (docs/performance.md).
#pragma once

#include <string>
#include <vector>

#include "shadelab/scene/scene.hpp"

namespace shadelab {

struct BenchCase {
  std::string name;  // e.g. "torus 1M, gouraud, 8 lights, raster, 1 thread"
  Scene scene;
  RenderSettings settings;
};

struct BenchResult {
  std::string name;
  std::size_t triangles = 0;
  int width = 0, height = 0;
  int frames = 0;                     // frames timed (after the warm-ups)
  double prepare_ms = 0.0;            // the Renderer's construction and prepare()
  double median_ms = 0.0, min_ms = 0.0, max_ms = 0.0;  // per frame
};

// The benchmark torus's sizes: 10k = 100 x 50, 100k = 400 x 125, 1M = 1000 x 500 segments (2·U·V triangles).
struct TorusSize {
  const char* name;
  int segments_u, segments_v;
};
inline constexpr TorusSize kBenchTorusSizes[] = {{"10k", 100, 50}, {"100k", 400, 125}, {"1M", 1000, 500}};

// The benchmark scene (docs/performance.md; bench/scenes/torus-8L*.json are this scene written out):
// the torus primitive, radii [1, 0.4], at 1920x1080 from eye (0, 2, 3) toward the origin (fov_y 45,
// near 0.1, far 100, black background), the gl model with Gouraud shading, global ambient 0.1, local
// viewer, one-sided, back faces culled; material ambient = diffuse = (0.8, 0.5, 0.25), specular 0.5,
// shininess 32. Eight gl lights k = 0..7 at (3 cos θk, 2.5, 3 sin θk, 1), θk = π/3 + kπ/4, no
// attenuation, colours c0 = 1 and c1..7 dim tints, ambient 0.05·ck, diffuse = specular = ck; lights
// from `enabled_lights` on are switched off ("1 light" = light 0 only).
Scene benchmark_torus_scene(int segments_u, int segments_v, int enabled_lights = 8);

// The named workloads: each built-in scene at its own settings (raster and ray), the benchmark torus
// at 10k / 100k / 1M × Gouraud / Phong × 1 / 8 lights on 1 thread and on all, and ray casting with
// shadow rays at 100k / 1M × 1 / 8 lights. `quick`: the 10k torus only (ray with shadows at 10k too).
std::vector<BenchCase> standard_bench_cases(bool quick);

// Prepares `c` once, renders `warmups` frames untimed, then times `frames` frames.
BenchResult run_bench_case(BenchCase c, int frames, int warmups = 1);

// The process's peak resident memory so far (getrusage's ru_maxrss), in MiB.
double peak_rss_mb();

}  // namespace shadelab
