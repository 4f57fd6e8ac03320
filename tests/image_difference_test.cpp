// The A/B difference image (app/viewer/image_difference.h): where two images
// differ, per pixel, on the false-colour ramp and its scale; no GL needed.
#include "app/viewer/image_difference.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "tracer/base/error.h"

namespace tracelab {
namespace {

// A width x height image whose pixel (x, y) is a pattern of x and y.
tracer::Image pattern(int width, int height) {
  tracer::Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      uint8_t* p = image.pixel(x, y);
      p[0] = uint8_t(20 + 7 * x);
      p[1] = uint8_t(40 + 5 * y);
      p[2] = uint8_t(90 + x + y);
      p[3] = 255;
    }
  return image;
}

std::array<uint8_t, 3> rgb_at(const tracer::Image& image, int x, int y) {
  const uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2]};
}

TEST(ImageDifference, IdenticalImagesAreZeroEverywhere) {
  const tracer::DisplayImage a = tracer::to_display(pattern(17, 9));
  const DifferenceImage d = difference_image(a, a);
  ASSERT_EQ(d.width, 17);
  ASSERT_EQ(d.height, 9);
  for (float v : d.values) EXPECT_EQ(v, 0.0f);
  EXPECT_EQ(d.largest(), 0.0f);
  EXPECT_EQ(d.percentile(0.99), 0.0f);
  // No division by zero: the smallest scale, and every pixel at the ramp's bottom.
  const float scale = difference_scale(d, DifferenceScale::largest, 0.0f);
  EXPECT_EQ(scale, kSmallestDifferenceScale);
  const tracer::Image colours = false_colour(d, scale);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 17; ++x) {
      EXPECT_EQ(rgb_at(colours, x, y), ramp_colour(0.0f));
      EXPECT_EQ(colours.pixel(x, y)[3], 255);
    }
}

// One pixel off by 51 in green (0.2 in display values): the difference sits
// at that pixel only, is the channel's difference, and takes the ramp's top
// on the "max" scale; on a fixed scale of 0.4 it sits half way up the ramp.
TEST(ImageDifference, OnePixelDifferenceLandsAtThatPixelOnTheRamp) {
  const tracer::Image a = pattern(12, 10);
  tracer::Image b = a;
  b.pixel(5, 3)[1] = uint8_t(a.pixel(5, 3)[1] + 51);
  const DifferenceImage d = difference_image(tracer::to_display(a), tracer::to_display(b));
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 12; ++x)
      if (x == 5 && y == 3)
        EXPECT_NEAR(d.at(x, y), 0.2f, 1e-6f);
      else
        EXPECT_EQ(d.at(x, y), 0.0f) << x << ", " << y;

  const float top = difference_scale(d, DifferenceScale::largest, 0.0f);
  EXPECT_NEAR(top, 0.2f, 1e-6f);
  const tracer::Image on_max = false_colour(d, top);
  EXPECT_EQ(rgb_at(on_max, 5, 3), ramp_colour(1.0f));
  EXPECT_EQ(rgb_at(on_max, 4, 3), ramp_colour(0.0f));
  EXPECT_EQ(rgb_at(on_max, 5, 2), ramp_colour(0.0f));

  const float fixed = difference_scale(d, DifferenceScale::fixed, 0.4f);
  EXPECT_EQ(fixed, 0.4f);
  EXPECT_EQ(rgb_at(false_colour(d, fixed), 5, 3), ramp_colour(0.5f));
  // One pixel in 120 is above the 99th percentile (rank 119 of 120): p99 is 0, the smallest scale.
  EXPECT_EQ(difference_scale(d, DifferenceScale::percentile_99, 0.0f), kSmallestDifferenceScale);
}

// The ramp: dark at 0, pale yellow at 1, lighter all the way (a larger error
// never looks darker), clamped outside [0, 1].
TEST(ImageDifference, RampRisesFromDarkToPaleYellow) {
  const auto lightness = [](std::array<uint8_t, 3> c) {
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
  };
  EXPECT_LE(lightness(ramp_colour(0.0f)), 3.0);
  const std::array<uint8_t, 3> top = ramp_colour(1.0f);
  EXPECT_GE(top[0], 240);
  EXPECT_GE(top[1], 240);
  EXPECT_GE(top[2], 140);
  double previous = -1.0;
  for (int i = 0; i <= 64; ++i) {
    const double l = lightness(ramp_colour(float(i) / 64.0f));
    EXPECT_GE(l, previous) << "at " << i << "/64";
    previous = l;
  }
  EXPECT_EQ(ramp_colour(-1.0f), ramp_colour(0.0f));
  EXPECT_EQ(ramp_colour(7.0f), ramp_colour(1.0f));
}

TEST(ImageDifference, ScalesAreTheLargestAndThe99thPercentile) {
  DifferenceImage d{100, 1, {}};
  for (int i = 0; i < 100; ++i) d.values.push_back(float(i + 1) / 100.0f);  // 0.01 ... 1
  EXPECT_FLOAT_EQ(difference_scale(d, DifferenceScale::largest, 0.0f), 1.0f);
  EXPECT_FLOAT_EQ(difference_scale(d, DifferenceScale::percentile_99, 0.0f), 0.99f);
  EXPECT_FLOAT_EQ(d.percentile(0.5), 0.5f);
  EXPECT_FLOAT_EQ(difference_scale(d, DifferenceScale::fixed, 0.25f), 0.25f);
  // Above the scale: the ramp's top, clamped.
  const tracer::Image colours = false_colour(d, 0.25f);
  EXPECT_EQ(rgb_at(colours, 99, 0), ramp_colour(1.0f));
  EXPECT_EQ(rgb_at(colours, 24, 0), ramp_colour(1.0f));
}

TEST(ImageDifference, ImagesOfDifferentSizesDoNotCompare) {
  EXPECT_THROW(
      difference_image(tracer::to_display(pattern(4, 4)), tracer::to_display(pattern(4, 5))),
      tracer::InputError);
}

}  // namespace
}  // namespace tracelab
