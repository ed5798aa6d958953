// Rasterization rules on tiny images: watertight shared edges, the top-left fill rule, degenerate and
// huge triangles. Coordinates are in quarter pixels, so an exact integer oracle says what is inside.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "raster_testing.hpp"

namespace {

using namespace raster_testing;

constexpr int kSize = 8;

// A triangle in window coordinates, in units of 1/4 pixel.
using QuarterTriangle = std::array<std::array<std::int64_t, 2>, 3>;

std::int64_t orient(const std::array<std::int64_t, 2>& a, const std::array<std::int64_t, 2>& b, std::int64_t px,
                    std::int64_t py) {
  return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
}

// The signs of the point against the three edges, oriented so that inside is positive.
std::array<std::int64_t, 3> edge_signs(const QuarterTriangle& t, std::int64_t px, std::int64_t py) {
  const std::int64_t area = orient(t[0], t[1], t[2][0], t[2][1]);
  const std::int64_t s = area > 0 ? 1 : -1;
  return {s * orient(t[0], t[1], px, py), s * orient(t[1], t[2], px, py), s * orient(t[2], t[0], px, py)};
}

struct Expected {
  std::vector<int> in_union;  // 1 where the pixel centre is in the closed union
  std::string problem;        // non-empty when a centre lies on the outer boundary (a badly chosen case)
};

// The pixels whose centres lie in the union of the closed triangles. A centre on the boundary of exactly
// one triangle and inside none lies on the union's outer boundary, where the fill rule (not the union)
// decides; the cases below avoid that, and this says so if one does not.
Expected expected_union(const std::vector<QuarterTriangle>& triangles) {
  Expected e;
  e.in_union.assign(kSize * kSize, 0);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::int64_t px = 4 * x + 2, py = 4 * y + 2;
      int strictly_inside = 0, on_boundary = 0;
      for (const QuarterTriangle& t : triangles) {
        const auto s = edge_signs(t, px, py);
        if (s[0] > 0 && s[1] > 0 && s[2] > 0) ++strictly_inside;
        else if (s[0] >= 0 && s[1] >= 0 && s[2] >= 0) ++on_boundary;
      }
      if (strictly_inside + on_boundary > 0) e.in_union[static_cast<std::size_t>(y * kSize + x)] = 1;
      if (strictly_inside == 0 && on_boundary == 1)
        e.problem.append(std::to_string(x)).append(",").append(std::to_string(y)).append(" ");
    }
  return e;
}

TriangleSoup soup_of(const std::vector<QuarterTriangle>& triangles) {
  TriangleSoup soup;
  for (const QuarterTriangle& t : triangles) {
    std::array<Vec3, 3> p;
    for (int k = 0; k < 3; ++k) p[k] = ndc_of_window(kSize, kSize, t[k][0] / 4.0, t[k][1] / 4.0);
    soup.add(p[0], p[1], p[2]);
  }
  return soup;
}

int centres_on_shared_edges(const std::vector<QuarterTriangle>& triangles) {
  int n = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      int on = 0;
      for (const QuarterTriangle& t : triangles) {
        const auto s = edge_signs(t, 4 * x + 2, 4 * y + 2);
        if (s[0] >= 0 && s[1] >= 0 && s[2] >= 0 && (s[0] == 0 || s[1] == 0 || s[2] == 0)) ++on;
      }
      if (on >= 2) ++n;
    }
  return n;
}

// Every pixel of the union written exactly once, nothing outside it.
void expect_exactly_once(const std::vector<QuarterTriangle>& triangles, int min_centres_on_shared_edges) {
  const Expected e = expected_union(triangles);
  ASSERT_TRUE(e.problem.empty()) << "centres on the outer boundary: " << e.problem;
  ASSERT_GE(centres_on_shared_edges(triangles), min_centres_on_shared_edges) << "the case tests no shared edge";
  const std::vector<int> counts = coverage_counts(soup_of(triangles), kSize, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * kSize + x);
      EXPECT_EQ(counts[i], e.in_union[i]) << "pixel (" << x << ", " << y << ")";
    }
}

QuarterTriangle q(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t cx, std::int64_t cy) {
  return QuarterTriangle{{{ax, ay}, {bx, by}, {cx, cy}}};
}

TEST(Coverage, DiagonalSharedEdgeThroughPixelCentresIsCoveredOnce) {
  // A square (0.25 .. 7.75)² split along y = x, which passes through every centre (i + ½, i + ½).
  expect_exactly_once({q(1, 1, 31, 1, 31, 31), q(1, 1, 31, 31, 1, 31)}, 8);
  // The other winding of the second triangle, and the other diagonal (x + y = 8 passes through centres).
  expect_exactly_once({q(1, 1, 31, 1, 31, 31), q(1, 1, 1, 31, 31, 31)}, 8);
  expect_exactly_once({q(31, 1, 1, 31, 1, 1), q(31, 1, 31, 31, 1, 31)}, 7);
}

TEST(Coverage, VerticalSharedEdgeThroughPixelCentresIsCoveredOnce) {
  // Shared edge x = 4.5 from y = 0.25 to y = 7.75.
  expect_exactly_once({q(18, 1, 18, 31, 1, 15), q(18, 1, 31, 17, 18, 31)}, 8);
}

TEST(Coverage, HorizontalSharedEdgeThroughPixelCentresIsCoveredOnce) {
  // Shared edge y = 4.5 from x = 0.25 to x = 7.75.
  expect_exactly_once({q(1, 18, 15, 1, 31, 18), q(1, 18, 31, 18, 17, 31)}, 8);
}

TEST(Coverage, FanAroundAVertexAtAPixelCentreCoversEachPixelOnce) {
  // Eight triangles around the centre of pixel (4, 4), spokes along the axes and the diagonals.
  const std::int64_t c = 18;
  const std::array<std::array<std::int64_t, 2>, 8> rim{{{31, 18}, {29, 29}, {18, 31}, {7, 29}, {5, 18}, {7, 7},
                                                        {18, 5}, {29, 7}}};
  std::vector<QuarterTriangle> fan;
  for (std::size_t i = 0; i < rim.size(); ++i) {
    const auto& a = rim[i];
    const auto& b = rim[(i + 1) % rim.size()];
    fan.push_back(i % 2 ? q(c, c, a[0], a[1], b[0], b[1]) : q(b[0], b[1], a[0], a[1], c, c));  // both windings
  }
  expect_exactly_once(fan, 9);
  const std::vector<int> counts = coverage_counts(soup_of(fan), kSize, kSize);
  EXPECT_EQ(counts[4 * kSize + 4], 1);  // the shared vertex's own pixel
}

TEST(Coverage, TopLeftRuleOnASquareSplitIntoTwoTriangles) {
  // The square [1.5, 5.5]² with its edges exactly on pixel centres. Triangle A has the top and the left
  // edge: their centres are covered; its hypotenuse (x + y = 7) is a right edge: not covered.
  const std::vector<QuarterTriangle> a{q(6, 6, 22, 6, 6, 22)};
  const std::vector<QuarterTriangle> b{q(22, 6, 22, 22, 6, 22)};  // right and bottom edges; a left hypotenuse
  for (const bool reversed : {false, true}) {
    auto wound = [&](std::vector<QuarterTriangle> t) {
      if (reversed) std::swap(t[0][1], t[0][2]);  // the rule must not depend on the winding
      return coverage_counts(soup_of(t), kSize, kSize);
    };
    const std::vector<int> ca = wound(a), cb = wound(b);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const std::size_t i = static_cast<std::size_t>(y * kSize + x);
        const int in_a = x >= 1 && y >= 1 && x + y <= 5;  // left x = 1.5 in, top y = 1.5 in, x + y + 1 = 7 out
        const int in_b = x <= 4 && y <= 4 && x + y >= 6;  // right x = 5.5 out, bottom y = 5.5 out, diagonal in
        EXPECT_EQ(ca[i], in_a) << "A, pixel (" << x << ", " << y << ")";
        EXPECT_EQ(cb[i], in_b) << "B, pixel (" << x << ", " << y << ")";
      }
  }
}

TEST(Coverage, DegenerateTrianglesProduceNothing) {
  TriangleSoup soup;
  soup.add(ndc_of_window(kSize, kSize, 1, 1), ndc_of_window(kSize, kSize, 7, 7), ndc_of_window(kSize, kSize, 4, 4));
  soup.add(ndc_of_window(kSize, kSize, 2, 2), ndc_of_window(kSize, kSize, 2, 2), ndc_of_window(kSize, kSize, 6, 3));
  const std::vector<int> counts = coverage_counts(soup, kSize, kSize);
  for (int c : counts) EXPECT_EQ(c, 0);
}

TEST(Coverage, HugeTriangleFarBeyondTheGuardBandCoversTheScreenOnce) {
  // Vertices 10^4 screens away: clipped against the guard band, then every pixel exactly once.
  TriangleSoup soup;
  soup.add(Vec3(-2e4f, -2e4f, 0), Vec3(2e4f, -2e4f, 0), Vec3(0, 3e4f, 0));
  for (int threads : {1, 3}) {
    const std::vector<int> counts = coverage_counts(soup, 100, 70, threads);
    for (int c : counts) ASSERT_EQ(c, 1);
  }
}

TEST(Coverage, TrianglesCompletelyOffScreenAreRejected) {
  TriangleSoup soup;
  soup.add(Vec3(1.5f, 0, 0), Vec3(3, 0, 0), Vec3(2, 1, 0));       // right of the screen
  soup.add(Vec3(-0.5f, 0, 2), Vec3(0.5f, 0, 2), Vec3(0, 1, 2));   // beyond the far plane
  const std::vector<int> counts = coverage_counts(soup, kSize, kSize);
  for (int c : counts) EXPECT_EQ(c, 0);
}

}  // namespace
