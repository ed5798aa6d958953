# Benchmarks (Google Benchmark). Debian builds libbenchmark without NDEBUG, so it prints a
# "Library was built as DEBUG" warning; the timings of shadelab's own (Release) code are still valid.
add_executable(shadelab_bench render_bench.cpp)
target_link_libraries(shadelab_bench PRIVATE shadelab benchmark::benchmark_main)
shadelab_warnings(shadelab_bench)

# The hot parts alone: vertex stage, triangle setup, small and large triangles, BVH build, primary and
# shadow rays per ray, on the benchmark torus (bench/stages_bench.cpp).
add_executable(shadelab_stages_bench stages_bench.cpp)
target_link_libraries(shadelab_stages_bench PRIVATE shadelab benchmark::benchmark_main)
shadelab_warnings(shadelab_stages_bench)

# The benchmark scene through Mesa's llvmpipe (OSMesa, a GLSL program), side by side with shadelab's
# prepared Renderer in one run (docs/performance.md). An optional extra: built only where OSMesa is.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
if(OSMESA_FOUND)
  add_executable(shadelab_bench_llvmpipe llvmpipe_bench.cpp)
  target_link_libraries(shadelab_bench_llvmpipe PRIVATE shadelab PkgConfig::OSMESA)
  shadelab_warnings(shadelab_bench_llvmpipe)
endif()

# Embree and the own BVH on the benchmark torus: build, ray kernel and whole ray-cast frames (plain main).
add_executable(shadelab_ray_accel_bench ray_accel_bench.cpp)
target_link_libraries(shadelab_ray_accel_bench PRIVATE shadelab)
shadelab_warnings(shadelab_ray_accel_bench)

# The shading core per point: the scalar shade_side() loop against the SIMD shade_batch().
add_executable(shadelab_shading_bench shading_bench.cpp)
target_link_libraries(shadelab_shading_bench PRIVATE shadelab benchmark::benchmark_main)
shadelab_warnings(shadelab_shading_bench)
