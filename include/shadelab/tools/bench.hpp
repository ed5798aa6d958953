// shadelab/tools/bench.hpp — `shadelab bench`: whole frames timed the way a user meets them.
//
// Each case renders a full frame several times and reports the median (and the fastest and slowest),
// so one slow run on a busy machine does not decide the figure. bench/ holds the Google Benchmark
// programs and the side-by-side comparison with Mesa's llvmpipe; this is the same idea without a
// build of its own.
#pragma once

#include <string>
#include <vector>

#include "shadelab/scene/scene.hpp"

namespace shadelab {

struct BenchCase {
  std::string name;     // e.g. "torus 1M, 1920x1080, gl + gouraud, raster"
  Scene scene;
  RenderSettings settings;
};

struct BenchResult {
  std::string name;
  std::size_t triangles = 0;
  double median_ms = 0.0, min_ms = 0.0, max_ms = 0.0;
};

// The benchmark torus of SCENE_FORMAT.md (radii 1 and 0.4) under one OpenGL light, framed by its
// camera; 1024 x 512 segments give 1,048,576 triangles. bench/ and `shadelab bench` draw this frame.
Scene benchmark_torus_scene(int segments_u, int segments_v);

// The standard set: the built-in scenes at 800x600 in each back end, and the 1080p benchmark torus
// (1024 x 512 segments, 1,048,576 triangles; 64 x 32 with `quick`).
std::vector<BenchCase> standard_bench_cases(bool quick);

// Renders `c` `repetitions` times (after one warm-up frame) and reports the timings.
BenchResult run_bench_case(const BenchCase& c, int repetitions);

}  // namespace shadelab
