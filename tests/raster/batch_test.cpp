// Draws of more triangles than one batch (pipeline.hpp): batches go through in submission order, so the
// first of many coplanar triangles keeps every pixel (GL_LESS), whatever the number of threads.
#include <gtest/gtest.h>

#include "raster_testing.hpp"

namespace {

using namespace raster_testing;

// Colours each fragment by its triangle's index.
struct PrimitiveIdShader {
  static constexpr int varying_count = 0;
  Vec4 vertex(const VertexInput& in, Varyings<0>&) const { return Vec4(in.position, 1.0f); }
  Vec3 fragment(const Varyings<0>&, const FragmentContext& ctx) const {
    return Vec3(static_cast<float>(ctx.primitive_id), 0.0f, 0.0f);
  }
};

TEST(Batches, FirstOfManyCoplanarTrianglesWinsAcrossBatchBoundaries) {
  constexpr int kSize = 64;
  const std::size_t count = 3 * kBatchChunks * kTriangleChunk + 123;  // several batches and a partial one
  TriangleSoup soup;
  // Triangle i covers the pixels of row i % kSize; a later triangle over the same row never passes.
  for (std::size_t i = 0; i < count; ++i) {
    const double y = static_cast<double>(i % kSize);
    soup.add(ndc_of_window(kSize, kSize, 0.0, y, 0.25), ndc_of_window(kSize, kSize, 0.0, y + 1.0, 0.25),
             ndc_of_window(kSize, kSize, kSize, y + 1.0, 0.25));
  }
  for (int threads : {1, 2, 3}) {
    RenderTarget target(kSize, kSize);
    DrawOptions options;
    options.threads = threads;
    draw(PrimitiveIdShader{}, soup.view(), target, options);
    for (int y = 1; y < kSize; ++y) {  // row 0's first triangle, 0, draws the background's colour
      int covered = 0;
      for (int x = 0; x < kSize; ++x) {
        const float id = target.colour.pixels[static_cast<std::size_t>(y * kSize + x)].x;
        if (id == 0.0f) continue;  // not covered
        ++covered;
        ASSERT_EQ(id, static_cast<float>(y)) << "pixel " << x << "," << y << " threads " << threads;
      }
      EXPECT_GT(covered, 0) << "row " << y;
    }
  }
}

}  // namespace
