#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "shadelab/core/parallel.hpp"

namespace {

using shadelab::parallel_for;

TEST(Parallel, EveryItemRunsExactlyOnceOnAnyNumberOfThreads) {
  for (int threads : {1, 2, 3, 8, 0}) {
    std::vector<std::atomic<int>> hits(1000);
    parallel_for(hits.size(), threads, [&](std::size_t i) { hits[i].fetch_add(1); });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1) << "threads=" << threads;
  }
}

TEST(Parallel, ZeroItemsCallsNothing) {
  int calls = 0;
  parallel_for(0, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(Parallel, AnExceptionReachesTheCaller) {
  EXPECT_THROW(parallel_for(100, 4,
                            [](std::size_t i) {
                              if (i == 37) throw std::runtime_error("item 37");
                            }),
               std::runtime_error);
}

TEST(Parallel, ResolveThreads) {
  EXPECT_EQ(shadelab::resolve_threads(3), 3);
  EXPECT_GE(shadelab::resolve_threads(0), 1);
}

}  // namespace
