#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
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

namespace {

using shadelab::PixelRect;

// Every pixel of a width × height image lies in exactly one tile, each tile lies inside the image and
// no tile is larger than tile_size²: sizes that divide evenly, ones that leave a partial last column
// and row, images smaller than one tile, and one-pixel tiles, on any number of threads.
TEST(ParallelTiles, EveryPixelIsCoveredExactlyOnceAndTilesAreClippedToTheImage) {
  struct Case {
    int width, height, tile;
  };
  for (const Case c : {Case{64, 64, 16}, Case{67, 33, 16}, Case{5, 3, 16}, Case{17, 1, 4}, Case{7, 9, 1}}) {
    for (int threads : {1, 2, 3, 8, 0}) {
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height));
      std::atomic<int> calls{0}, outside{0}, too_large{0};
      shadelab::parallel_for_tiles(c.width, c.height, c.tile, threads, [&](const PixelRect& r) {
        calls.fetch_add(1);
        if (r.empty() || r.min_x < 0 || r.min_y < 0 || r.max_x >= c.width || r.max_y >= c.height) {
          outside.fetch_add(1);
          return;
        }
        if (r.max_x - r.min_x + 1 > c.tile || r.max_y - r.min_y + 1 > c.tile) too_large.fetch_add(1);
        for (int y = r.min_y; y <= r.max_y; ++y)
          for (int x = r.min_x; x <= r.max_x; ++x) hits[static_cast<std::size_t>(y * c.width + x)].fetch_add(1);
      });
      const std::string where = std::to_string(c.width) + "x" + std::to_string(c.height) + " tile " +
                                std::to_string(c.tile) + " threads " + std::to_string(threads);
      EXPECT_EQ(outside.load(), 0) << where;
      EXPECT_EQ(too_large.load(), 0) << where;
      // ceil(w / t) · ceil(h / t) tiles: no empty tile is handed out.
      EXPECT_EQ(calls.load(), ((c.width + c.tile - 1) / c.tile) * ((c.height + c.tile - 1) / c.tile)) << where;
      for (std::size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i].load(), 1) << where << " pixel " << i;
    }
  }
}

// The edge tiles of a 67 × 33 image in 16² tiles: the last column is 3 pixels wide, the last row 1 high.
TEST(ParallelTiles, TheLastColumnAndRowAreClipped) {
  const shadelab::TileGrid grid = shadelab::make_tile_grid(67, 33, 16);
  ASSERT_EQ(grid.columns, 5);
  ASSERT_EQ(grid.rows, 3);
  const PixelRect corner = grid.tile_rect(grid.tile_count() - 1);
  EXPECT_EQ(corner.min_x, 64);
  EXPECT_EQ(corner.max_x, 66);
  EXPECT_EQ(corner.min_y, 32);
  EXPECT_EQ(corner.max_y, 32);
  const PixelRect first = grid.tile_rect(0);
  EXPECT_EQ(first.min_x, 0);
  EXPECT_EQ(first.max_x, 15);
  EXPECT_EQ(first.max_y, 15);
}

// The indexed form hands each tile its own row-major index with its rectangle.
TEST(ParallelTiles, EachTileComesWithItsIndex) {
  const shadelab::TileGrid grid = shadelab::make_tile_grid(100, 50, 32);
  std::vector<std::atomic<int>> seen(grid.tile_count());
  std::atomic<int> mismatched{0};
  shadelab::parallel_for_tiles(grid, 0, [&](std::size_t tile, const PixelRect& r) {
    seen[tile].fetch_add(1);
    const PixelRect expected = grid.tile_rect(tile);
    if (r.min_x != expected.min_x || r.min_y != expected.min_y || r.max_x != expected.max_x || r.max_y != expected.max_y)
      mismatched.fetch_add(1);
    if (r.min_x != static_cast<int>(tile % 4) * 32 || r.min_y != static_cast<int>(tile / 4) * 32) mismatched.fetch_add(1);
  });
  EXPECT_EQ(mismatched.load(), 0);
  for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
}

TEST(ParallelTiles, AnEmptyImageCallsNothing) {
  int calls = 0;
  shadelab::parallel_for_tiles(0, 10, 16, 4, [&](const PixelRect&) { ++calls; });
  shadelab::parallel_for_tiles(10, 0, 16, 4, [&](const PixelRect&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
