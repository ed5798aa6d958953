# Benchmarks (Google Benchmark). Debian builds libbenchmark without NDEBUG, so it prints a
# "Library was built as DEBUG" warning; the timings of shadelab's own (Release) code are still valid.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(shadelab_bench ${bench_sources})
target_link_libraries(shadelab_bench PRIVATE shadelab benchmark::benchmark_main)
shadelab_warnings(shadelab_bench)
