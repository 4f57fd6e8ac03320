// Error measures and float images (image_error.h, float_image.h): identical
// images measure zero, known differences measure what they are, PFM files
// round-trip, and bad files say what is wrong.
#include "tracer/image/image_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tests/test_scenes.h"
#include "tracer/base/error.h"
#include "tracer/image/float_image.h"
#include "tracer/image/image.h"

namespace tracer {
namespace {

TEST(ImageError, IdenticalImagesMeasureZero) {
  Image a(4, 3);
  for (size_t i = 0; i < a.rgba.size(); ++i) a.rgba[i] = uint8_t(i * 7);
  const ImageError e = measure_error(to_display(a), to_display(a));
  EXPECT_EQ(e.rmse, 0.0);
  EXPECT_TRUE(std::isinf(e.psnr_db));
  EXPECT_EQ(e.differing_pixels, 0);
  EXPECT_EQ(e.pixels, 12);
}

TEST(ImageError, OneChangedPixelMeasuresItsDifference) {
  Image a(2, 2), b(2, 2);
  b.pixel(1, 0)[0] = 255;  // one channel of one pixel: full scale
  const ImageError e = measure_error(to_display(b), to_display(a));
  EXPECT_EQ(e.differing_pixels, 1);
  EXPECT_DOUBLE_EQ(e.max_absolute, 1.0);
  EXPECT_NEAR(e.rmse, std::sqrt(1.0 / 12.0), 1e-12);
  EXPECT_NEAR(e.mean_absolute, 1.0 / 12.0, 1e-12);
  EXPECT_NEAR(e.psnr_db, 20.0 * std::log10(1.0 / std::sqrt(1.0 / 12.0)), 1e-9);
  EXPECT_DOUBLE_EQ(e.differing_share(), 0.25);
}

TEST(ImageError, FloatImagesMeetEightBitOnesAsDisplayed) {
  FloatImage linear(1, 1);
  linear.at(0, 0) = glm::vec3(0.5f, 2.0f, -1.0f);  // over-bright clamps to 1, negative to 0
  const DisplayImage shown = to_display(linear);
  EXPECT_NEAR(shown.rgb[0], std::pow(0.5f, 1.0f / 2.2f), 1e-6);
  EXPECT_EQ(shown.rgb[1], 1.0f);
  EXPECT_EQ(shown.rgb[2], 0.0f);
}

TEST(ImageError, SizesMustMatch) {
  EXPECT_THROW(measure_error(to_display(Image(2, 2)), to_display(Image(2, 3))), InputError);
}

TEST(FloatImage, PfmRoundTripsExactly) {
  const tests::TempDir dir;
  FloatImage image(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      image.at(x, y) = glm::vec3(x * 0.1f, y * 1e-7f, -float(x + y) * 3e5f);
  write_pfm(image, dir.file("a.pfm"));
  const FloatImage back = read_pfm(dir.file("a.pfm"));
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  EXPECT_EQ(back.rgb, image.rgb);
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.pfm.partial")));
}

TEST(FloatImage, BrokenPfmNamesTheFile) {
  const tests::TempDir dir;
  const std::string text = dir.write("bad.pfm", "P6\n2 2\n255\n");
  try {
    read_pfm(text);
    FAIL() << "read a PPM as PFM";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.pfm"), std::string::npos) << e.what();
  }
  const std::string short_file = dir.write("short.pfm", "PF\n4 4\n-1.0\n0123");
  EXPECT_THROW(read_pfm(short_file), InputError);
}

// stb reads many formats; a .png must be a PNG. This PPM header (found by
// the fuzzer) crashed Debian's stb PNM reader before the signature check.
TEST(Image, OnlyPngBytesReachTheDecoder) {
  const std::string ppm(
      "P6322\n32\n6738 7\0"
      "22225221",
      24);
  try {
    decode_png(ppm, "fuzz.png");
    FAIL() << "decoded a PPM as PNG";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fuzz.png: not a PNG"), std::string::npos) << e.what();
  }
  EXPECT_THROW(decode_png("", "empty.png"), InputError);
  EXPECT_THROW(decode_png("\x89PNG", "short.png"), InputError);
  Image image(3, 2);
  image.rgba[5] = 200;
  const Image back = decode_png(encode_png(image), "round.png");
  EXPECT_EQ(back.rgba, image.rgba);
}

}  // namespace
}  // namespace tracer
