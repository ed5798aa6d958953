// src/core/parallel.cpp — parallel_for on a persistent pool of worker threads (parallel.hpp).
//
// A frame makes dozens of parallel_for calls (vertex chunks, every batch of triangles, every batch's
// tiles); starting threads for each cost more than the work of a small one. The pool's workers are
// started once, on first use, sleep between calls, and are joined when the program exits (no detached
// threads). A call the pool cannot take — one made while the pool is busy (a nested parallel_for, or two
// callers at once), or one wanting more threads than the pool has — starts its own threads as before.
#include "shadelab/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace shadelab {
namespace {

// One parallel_for's items, handed out by an atomic counter to the caller and the workers that join.
struct Job {
  std::size_t count = 0;
  const std::function<void(std::size_t)>* body = nullptr;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;

  void work() {
    for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
      try {
        (*body)(i);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next.store(count);  // stop handing out work
      }
    }
  }
};

// Runs `job` on the calling thread and workers - 1 threads of its own.
void run_on_new_threads(Job& job, std::size_t workers) {
  std::vector<std::jthread> pool;
  pool.reserve(workers - 1);
  try {
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back([&job] { job.work(); });
  } catch (const std::system_error&) {
    // Out of threads (EAGAIN: a ulimit, a container's pids limit): the ones started, and this one, do it all.
  }
  job.work();
}  // jthreads join here

class WorkerPool {
 public:
  explicit WorkerPool(std::size_t size) {
    threads_.reserve(size);
    try {
      for (std::size_t i = 0; i < size; ++i) threads_.emplace_back([this] { serve(); });
    } catch (const std::system_error&) {
      // A smaller pool: size() says how many started, and parallel_for asks no more of it.
    }
  }
  ~WorkerPool() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    threads_.clear();  // joins every worker
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  std::size_t size() const { return threads_.size(); }

  // Runs `job` on the caller and `helpers` workers; false (nothing run) when the pool is busy.
  bool try_run(Job& job, std::size_t helpers) {
    if (busy_.exchange(true, std::memory_order_acquire)) return false;
    {
      std::lock_guard lock(mutex_);
      job_ = &job;
      wanted_ = helpers;
      ++generation_;
    }
    wake_.notify_all();
    job.work();
    std::unique_lock lock(mutex_);
    job_ = nullptr;  // a worker waking late must not join a finished job
    done_.wait(lock, [&] { return active_ == 0; });
    busy_.store(false, std::memory_order_release);
    return true;
  }

 private:
  void serve() {
    std::uint64_t seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      if (job_ == nullptr || wanted_ == 0) continue;  // finished already, or enough helpers
      --wanted_;
      ++active_;
      Job* job = job_;
      lock.unlock();
      job->work();
      lock.lock();
      if (--active_ == 0) done_.notify_all();
    }
  }

  // Set by the caller whose job the pool runs (an atomic, not a mutex: the owner itself may ask again,
  // from a nested call, and must get "busy" rather than undefined behaviour).
  std::atomic<bool> busy_{false};
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  Job* job_ = nullptr;
  std::size_t wanted_ = 0;  // helpers the current job still wants
  std::size_t active_ = 0;  // workers inside the current job
  std::uint64_t generation_ = 0;
  bool stopping_ = false;
  std::vector<std::jthread> threads_;
};

WorkerPool& worker_pool() {
  static WorkerPool pool(static_cast<std::size_t>(hardware_threads() - 1));  // the caller is the last thread
  return pool;
}

}  // namespace

int hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

int resolve_threads(int requested) {
  return requested > 0 ? std::min(requested, kMaxThreadsPerCore * hardware_threads()) : hardware_threads();
}

void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& body) {
  const std::size_t workers = std::min<std::size_t>(count, static_cast<std::size_t>(resolve_threads(threads)));
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  Job job;
  job.count = count;
  job.body = &body;
  WorkerPool& pool = worker_pool();
  if (workers - 1 > pool.size() || !pool.try_run(job, workers - 1)) run_on_new_threads(job, workers);
  if (job.failure) std::rethrow_exception(job.failure);
}

TileGrid make_tile_grid(int width, int height, int tile_size) {
  assert(width >= 0 && height >= 0 && tile_size > 0);
  return TileGrid{width, height, tile_size, (width + tile_size - 1) / tile_size, (height + tile_size - 1) / tile_size};
}

PixelRect TileGrid::tile_rect(std::size_t index) const {
  const int tx = static_cast<int>(index % static_cast<std::size_t>(columns));
  const int ty = static_cast<int>(index / static_cast<std::size_t>(columns));
  return PixelRect{tx * tile_size, ty * tile_size, std::min(width, (tx + 1) * tile_size) - 1,
                   std::min(height, (ty + 1) * tile_size) - 1};
}

void parallel_for_tiles(const TileGrid& grid, int threads, const std::function<void(std::size_t, const PixelRect&)>& fn) {
  parallel_for(grid.tile_count(), threads, [&](std::size_t tile) { fn(tile, grid.tile_rect(tile)); });
}

void parallel_for_tiles(int width, int height, int tile_size, int threads,
                        const std::function<void(const PixelRect&)>& fn) {
  const TileGrid grid = make_tile_grid(width, height, tile_size);
  parallel_for(grid.tile_count(), threads, [&](std::size_t tile) { fn(grid.tile_rect(tile)); });
}

}  // namespace shadelab
