// Tests of image/encode: the sRGB transfer curve, 8-bit quantisation and apply_encoding.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "shadelab/image/encode.hpp"

namespace shadelab {
namespace {

TEST(Srgb, KnownValues) {
  EXPECT_EQ(linear_to_srgb(0.0f), 0.0f);
  EXPECT_NEAR(linear_to_srgb(1.0f), 1.0f, 1e-6f);
  // 1.055·0.5^(1/2.4) − 0.055 = 0.735356983...
  EXPECT_NEAR(linear_to_srgb(0.5f), 0.735357f, 1e-6f);
  // The linear segment: 12.92·c.
  EXPECT_NEAR(linear_to_srgb(0.001f), 0.01292f, 1e-7f);
  EXPECT_EQ(srgb_to_linear(0.0f), 0.0f);
  EXPECT_NEAR(srgb_to_linear(1.0f), 1.0f, 1e-6f);
  EXPECT_NEAR(srgb_to_linear(0.735357f), 0.5f, 1e-6f);
  EXPECT_NEAR(srgb_to_linear(0.01292f), 0.001f, 1e-7f);
}

TEST(Srgb, ContinuousAtTheSegmentBoundary) {
  // Both pieces meet at c = 0.0031308 (C = 0.04045) only to within the standard's rounding of its
  // constants: 12.92·c = 0.040449936 and 1.055·c^(1/2.4) − 0.055 = 0.040449907, a 3e-8 step down
  // (below one float ulp at 0.04 is 3.7e-9, so in float the curve dips by a few ulps there).
  const float c = 0.0031308f;
  const float below = linear_to_srgb(std::nextafter(c, 0.0f));
  const float at = linear_to_srgb(c);
  const float above = linear_to_srgb(std::nextafter(c, 1.0f));
  EXPECT_NEAR(at, 0.04045f, 1e-5f);
  EXPECT_NEAR(below, at, 1e-5f);
  EXPECT_NEAR(above, at, 1e-5f);
  EXPECT_NEAR(12.92f * c, 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f, 1e-7f);
  EXPECT_NEAR(srgb_to_linear(std::nextafter(0.04045f, 0.0f)), srgb_to_linear(std::nextafter(0.04045f, 1.0f)), 1e-6f);
}

TEST(Srgb, RoundTrip) {
  for (int i = 0; i <= 1000; ++i) {
    const float c = static_cast<float>(i) / 1000.0f;
    EXPECT_NEAR(srgb_to_linear(linear_to_srgb(c)), c, 2e-6f + 2e-6f * c) << "c = " << c;
  }
}

TEST(Srgb, MonotonicOnTheUnitInterval) {
  float previous = -1.0f;
  for (int i = 0; i <= 4096; ++i) {
    const float encoded = linear_to_srgb(static_cast<float>(i) / 4096.0f);
    EXPECT_GT(encoded, previous);
    previous = encoded;
  }
}

TEST(Srgb, ExtendedOutsideTheUnitInterval) {
  // Above 1: the same power law, so it keeps increasing and round-trips.
  EXPECT_NEAR(linear_to_srgb(4.0f), 1.055f * std::pow(4.0f, 1.0f / 2.4f) - 0.055f, 1e-5f);
  EXPECT_GT(linear_to_srgb(2.0f), 1.0f);
  EXPECT_NEAR(srgb_to_linear(linear_to_srgb(7.5f)), 7.5f, 1e-4f);
  // Below 0: mirrored.
  EXPECT_FLOAT_EQ(linear_to_srgb(-0.5f), -linear_to_srgb(0.5f));
  EXPECT_TRUE(std::isnan(linear_to_srgb(std::numeric_limits<float>::quiet_NaN())));
}

TEST(Quantize, RoundsToNearest) {
  EXPECT_EQ(quantize_8bit(0.0f), 0);
  EXPECT_EQ(quantize_8bit(1.0f), 255);
  EXPECT_EQ(quantize_8bit(0.5f), 128);  // 127.5 rounds up
  EXPECT_EQ(quantize_8bit(128.0f / 255.0f), 128);
  for (int v = 0; v < 255; ++v) {
    // Just below and above the half-way point between v and v + 1.
    const float half = (static_cast<float>(v) + 0.5f) / 255.0f;
    EXPECT_EQ(quantize_8bit(half - 1e-4f), v) << v;
    EXPECT_EQ(quantize_8bit(half + 1e-4f), v + 1) << v;
    EXPECT_EQ(quantize_8bit(static_cast<float>(v) / 255.0f), v) << v;
  }
}

TEST(Quantize, ClampsAndMapsNanToZero) {
  EXPECT_EQ(quantize_8bit(-0.1f), 0);
  EXPECT_EQ(quantize_8bit(-std::numeric_limits<float>::infinity()), 0);
  EXPECT_EQ(quantize_8bit(1.5f), 255);
  EXPECT_EQ(quantize_8bit(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(quantize_8bit(std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(ApplyEncoding, ExposureThenCurve) {
  Image image(2, 1, Vec3(0.25f));
  image.at(1, 0) = Vec3(3.0f, 0.0f, -1.0f);
  image.alpha = {0.5f, 1.0f};

  EncodeSettings linear{1.0f, OutputEncoding::linear};  // one stop up: ×2
  const Image doubled = apply_encoding(image, linear);
  EXPECT_FLOAT_EQ(doubled.at(0, 0).x, 0.5f);
  EXPECT_FLOAT_EQ(doubled.at(1, 0).x, 6.0f);  // not clamped: float formats keep it
  EXPECT_FLOAT_EQ(doubled.at(1, 0).z, -2.0f);
  EXPECT_EQ(doubled.alpha, image.alpha);  // coverage is not light

  EncodeSettings srgb{1.0f, OutputEncoding::srgb};
  const Image encoded = apply_encoding(image, srgb);
  EXPECT_NEAR(encoded.at(0, 0).x, 0.735357f, 1e-6f);
  EXPECT_NEAR(encoded.at(1, 0).x, linear_to_srgb(6.0f), 1e-6f);
  EXPECT_EQ(encoded.alpha, image.alpha);

  EncodeSettings identity{0.0f, OutputEncoding::linear};
  EXPECT_EQ(apply_encoding(image, identity).pixels, image.pixels);
}

}  // namespace
}  // namespace shadelab
