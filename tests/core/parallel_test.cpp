#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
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

namespace {

// The pool serves call after call; nested calls (a body calling parallel_for) and calls wanting more
// threads than there are cores still run every item exactly once.
TEST(Parallel, ManyCallsInARowEachRunEveryItemOnce) {
  for (int round = 0; round < 500; ++round) {
    std::vector<std::atomic<int>> hits(static_cast<std::size_t>(1 + round % 37));
    parallel_for(hits.size(), 0, [&](std::size_t i) { hits[i].fetch_add(1); });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1) << "round " << round;
  }
}

TEST(Parallel, NestedCallsRunEveryItemOnce) {
  std::vector<std::atomic<int>> hits(8 * 50);
  parallel_for(8, 0, [&](std::size_t outer) {
    parallel_for(50, 0, [&](std::size_t inner) { hits[outer * 50 + inner].fetch_add(1); });
  });
  for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
}

TEST(Parallel, CallsFromSeveralThreadsAtOnce) {
  std::vector<std::atomic<int>> hits(4 * 1000);
  {
    std::vector<std::jthread> callers;
    for (std::size_t c = 0; c < 4; ++c)
      callers.emplace_back([&, c] {
        for (int r = 0; r < 10; ++r)
          parallel_for(100, 0, [&](std::size_t i) { hits[c * 1000 + static_cast<std::size_t>(r) * 100 + i].fetch_add(1); });
      });
  }
  for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
}

TEST(Parallel, TheThreadAfterAnExceptionIsStillServed) {
  EXPECT_THROW(parallel_for(100, 0, [](std::size_t) { throw std::runtime_error("every item"); }), std::runtime_error);
  std::vector<std::atomic<int>> hits(100);
  parallel_for(hits.size(), 0, [&](std::size_t i) { hits[i].fetch_add(1); });
  for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
}

}  // namespace
