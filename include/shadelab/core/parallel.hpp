// shadelab/core/parallel.hpp — the one place where shadelab owns threads.
//
// Work is split into independent items (tiles, chunks of triangles) handed out by an atomic counter.
// The result never depends on the number of threads: each item writes only its own output.
// Stage code never creates threads or uses atomics itself.
#pragma once

#include <cstddef>
#include <functional>

namespace shadelab {

// The number of hardware threads (at least 1).
int hardware_threads();

// A requested thread count resolved: 0 means all hardware threads.
int resolve_threads(int requested);

// Calls body(i) for every i in [0, count), on `threads` threads (0: all cores; 1: the calling thread only).
// Exceptions thrown by `body` are rethrown on the calling thread after all workers stop.
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& body);

}  // namespace shadelab
