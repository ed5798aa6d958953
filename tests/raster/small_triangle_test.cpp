// The setup's small-triangle test (setup.hpp: a triangle whose bounds hold few pixel centres has them
// tested before any plane is computed, and is dropped when none is inside) against a brute-force integer
// oracle of the top-left rule: on random tiny triangles and slivers, many with edges and vertices exactly
// on pixel centres, the pixels drawn are exactly the oracle's.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "raster_testing.hpp"

namespace {

using namespace raster_testing;

constexpr int kSize = 16;
constexpr std::int64_t kUnit = 256;  // window coordinates in 1/256 pixel: exactly the snapping grid

using Point = std::array<std::int64_t, 2>;
using Triangle = std::array<Point, 3>;

// Which pixel centres are inside, by the top-left rule, evaluated directly on the snapped vertices.
std::vector<int> oracle_coverage(Triangle t) {
  std::vector<int> in(static_cast<std::size_t>(kSize * kSize), 0);
  std::int64_t area = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
  if (area == 0) return in;
  if (area < 0) std::swap(t[1], t[2]);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::int64_t px = x * kUnit + kUnit / 2, py = y * kUnit + kUnit / 2;
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        const Point& a = t[static_cast<std::size_t>(k)];
        const Point& b = t[static_cast<std::size_t>((k + 1) % 3)];
        const std::int64_t dx = b[0] - a[0], dy = b[1] - a[1];
        const std::int64_t e = dx * (py - a[1]) - dy * (px - a[0]);
        const bool top_left = dy < 0 || (dy == 0 && dx > 0);
        if (!(e > 0 || (e == 0 && top_left))) inside = false;
      }
      in[static_cast<std::size_t>(y * kSize + x)] = inside ? 1 : 0;
    }
  return in;
}

std::vector<int> drawn_coverage(const Triangle& t) {
  TriangleSoup soup;
  std::array<Vec3, 3> p;
  for (std::size_t k = 0; k < 3; ++k)
    p[k] = ndc_of_window(kSize, kSize, static_cast<double>(t[k][0]) / kUnit, static_cast<double>(t[k][1]) / kUnit);
  soup.add(p[0], p[1], p[2]);
  return coverage_counts(soup, kSize, kSize);
}

// Random tiny triangles and slivers; `grid` is the lattice the vertices sit on (128: pixel centres and
// corners only, so edges often pass exactly through centres).
Triangle random_triangle(std::mt19937& rng, std::int64_t grid, bool sliver) {
  std::uniform_int_distribution<std::int64_t> base(2 * kUnit / grid, 14 * kUnit / grid);
  const std::int64_t reach = sliver ? 10 * kUnit / grid : 2 * kUnit / grid;
  std::uniform_int_distribution<std::int64_t> offset(-reach, reach);
  Triangle t;
  t[0] = {base(rng) * grid, base(rng) * grid};
  t[1] = {t[0][0] + offset(rng) * grid, t[0][1] + offset(rng) * grid};
  if (sliver) {  // the third vertex near the midpoint of the first two
    std::uniform_int_distribution<std::int64_t> nudge(-2, 2);
    t[2] = {(t[0][0] + t[1][0]) / 2 + nudge(rng) * grid, (t[0][1] + t[1][1]) / 2 + nudge(rng) * grid};
  } else {
    t[2] = {t[0][0] + offset(rng) * grid, t[0][1] + offset(rng) * grid};
  }
  return t;
}

TEST(SmallTriangles, CoverageEqualsTheIntegerOracleOnRandomTinyTrianglesAndSlivers) {
  std::mt19937 rng(20240611u);
  int covering = 0, empty = 0;
  for (const std::int64_t grid : {std::int64_t{1}, std::int64_t{16}, std::int64_t{64}, std::int64_t{128}})
    for (const bool sliver : {false, true})
      for (int i = 0; i < 600; ++i) {
        const Triangle t = random_triangle(rng, grid, sliver);
        const std::vector<int> expected = oracle_coverage(t);
        const std::vector<int> drawn = drawn_coverage(t);
        ASSERT_EQ(drawn, expected) << "grid " << grid << (sliver ? " sliver " : " tiny ") << i << ": (" << t[0][0]
                                   << "," << t[0][1] << ") (" << t[1][0] << "," << t[1][1] << ") (" << t[2][0]
                                   << "," << t[2][1] << ") in 1/256 pixel";
        bool any = false;
        for (int v : expected) any = any || v != 0;
        ++(any ? covering : empty);
      }
  // Both outcomes of the small-triangle test were exercised many times.
  EXPECT_GT(covering, 500);
  EXPECT_GT(empty, 500);
}

}  // namespace
