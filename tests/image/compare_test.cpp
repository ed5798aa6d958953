// Tests of image/compare: the difference metrics on a pair small enough to check by hand.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "shadelab/image/compare.hpp"

namespace shadelab {
namespace {

TEST(CompareImages, KnownPair) {
  Image a(2, 2, Vec3(0.5f));
  Image b = a;
  b.at(0, 0) = Vec3(0.5f, 0.6f, 0.5f);  // one channel off by 0.1
  b.at(1, 1) = Vec3(0.2f, 0.5f, 0.5f);  // one channel off by 0.3
  const ImageDifference d = compare_images(a, b, 0.2f);
  EXPECT_NEAR(d.max_abs, 0.3f, 1e-6f);
  EXPECT_NEAR(d.mean_abs, (0.1 + 0.3) / 12.0, 1e-7);
  EXPECT_EQ(d.pixels_over, 1);
  EXPECT_DOUBLE_EQ(d.fraction_over, 0.25);

  const ImageDifference loose = compare_images(a, b, 0.5f);
  EXPECT_EQ(loose.pixels_over, 0);
  EXPECT_EQ(loose.fraction_over, 0.0);
}

TEST(CompareImages, IdenticalImagesDifferByNothing) {
  const Image a(3, 2, Vec3(0.1f, 0.2f, 0.3f));
  const ImageDifference d = compare_images(a, a, 0.0f);
  EXPECT_EQ(d.max_abs, 0.0f);
  EXPECT_EQ(d.mean_abs, 0.0);
  EXPECT_EQ(d.pixels_over, 0);
}

TEST(CompareImages, NanOnOneSideNeverPasses) {
  Image a(1, 1, Vec3(0.5f));
  Image b = a;
  b.at(0, 0).y = std::numeric_limits<float>::quiet_NaN();
  const ImageDifference d = compare_images(a, b, 1e9f);
  EXPECT_EQ(d.pixels_over, 1);
  EXPECT_TRUE(std::isinf(d.max_abs));
}

TEST(CompareImages, SizeMismatchThrows) {
  EXPECT_THROW(compare_images(Image(2, 2), Image(2, 3), 0.0f), std::invalid_argument);
  EXPECT_THROW(difference_image(Image(2, 2), Image(3, 2)), std::invalid_argument);
}

TEST(DifferenceImage, AbsoluteDifferenceTimesGain) {
  Image a(2, 1, Vec3(0.5f));
  Image b(2, 1, Vec3(0.5f));
  b.at(1, 0) = Vec3(0.25f, 0.75f, 0.5f);
  const Image diff = difference_image(a, b, 4.0f);
  ASSERT_EQ(diff.width, 2);
  ASSERT_EQ(diff.height, 1);
  EXPECT_EQ(diff.at(0, 0), Vec3(0.0f));
  EXPECT_FLOAT_EQ(diff.at(1, 0).x, 1.0f);
  EXPECT_FLOAT_EQ(diff.at(1, 0).y, 1.0f);
  EXPECT_FLOAT_EQ(diff.at(1, 0).z, 0.0f);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// Half the pixels off by 0.1 in every channel: MSE = 0.1²/2 = 0.005, RMSE = √0.005 ≈ 0.070711,
// PSNR = 20·log10(1/RMSE) = 10·log10(200) ≈ 23.0103 dB.
TEST(CompareImages, RmseAndPsnrOfAKnownPair) {
  Image a(4, 2, Vec3(0.5f));
  Image b = a;
  for (int x = 0; x < 4; ++x) b.at(x, 0) = Vec3(0.6f);
  const ImageDifference d = compare_images(a, b, 0.05f);
  EXPECT_NEAR(d.rmse, std::sqrt(0.005), 1e-6);
  EXPECT_NEAR(psnr(d.rmse), 10.0 * std::log10(200.0), 1e-4);
  EXPECT_NEAR(d.max_abs, 0.1f, 1e-6f);
  EXPECT_DOUBLE_EQ(d.fraction_over, 0.5);
  EXPECT_EQ(compare_images(a, a, 0.0f).rmse, 0.0);
  EXPECT_TRUE(std::isinf(psnr(0.0)));
  EXPECT_NEAR(psnr(0.5, 2.0), 20.0 * std::log10(4.0), 1e-12);
}

}  // namespace
}  // namespace shadelab
