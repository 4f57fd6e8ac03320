// encode_channel, the frame's byte by thresholds, against the formula it
// replaces (encode_channel_by_pow), on every float where the byte steps and
// on a sweep of all of [0, 1]; and the inputs outside it.
#include "tracer/image/display_encoding.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace {

using tracer::encode_channel;
using tracer::encode_channel_by_pow;

TEST(DisplayEncoding, EveryFloatNearEachStepGetsTheFormulasByte) {
  const auto& thresholds = tracer::display_encoding::kThresholds;
  for (unsigned k = 1; k < 256; ++k) {
    const uint32_t at = std::bit_cast<uint32_t>(thresholds[k]);
    EXPECT_EQ(encode_channel_by_pow(thresholds[k]), k);
    EXPECT_EQ(encode_channel_by_pow(std::bit_cast<float>(at - 1)), k - 1);
    // 4096 patterns either side: a formula that were not monotonic here
    // would show as a byte that differs.
    for (uint32_t bits = at - 4096; bits <= at + 4096; ++bits) {
      const float c = std::bit_cast<float>(bits);
      ASSERT_EQ(encode_channel(c), encode_channel_by_pow(c)) << "at " << c;
    }
  }
}

// The table's premise: no bucket of 2^16 floats holds two steps of the byte.
TEST(DisplayEncoding, EveryBucketSpansAtMostOneStep) {
  for (uint32_t b = 0; b < tracer::display_encoding::kBuckets - 1; ++b) {
    const int first = encode_channel_by_pow(std::bit_cast<float>(b << 16));
    const int last = encode_channel_by_pow(std::bit_cast<float>((b << 16) | 0xFFFFu));
    ASSERT_LE(last - first, 1) << "bucket " << b;
  }
}

TEST(DisplayEncoding, ASweepOfAllOfZeroToOneGetsTheFormulasByte) {
  const uint32_t one = std::bit_cast<uint32_t>(1.0f);
  for (uint32_t bits = 0; bits <= one; bits += 1021) {  // denormals included
    const float c = std::bit_cast<float>(bits);
    ASSERT_EQ(encode_channel(c), encode_channel_by_pow(c)) << "at " << c;
  }
}

TEST(DisplayEncoding, OutsideZeroToOneClampsAndNanIsBlack) {
  const float inf = std::numeric_limits<float>::infinity();
  for (const float c :
       {-0.0f, -1e-30f, -1.0f, -inf, 1.0f, 1.0000001f, 7.5f, 1e30f, inf,
        std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN()}) {
    EXPECT_EQ(encode_channel(c), encode_channel_by_pow(c)) << "at " << c;
  }
  EXPECT_EQ(encode_channel(1.0f), 255);
  EXPECT_EQ(encode_channel(0.0f), 0);
  EXPECT_EQ(encode_channel(std::numeric_limits<float>::quiet_NaN()), 0);
}

}  // namespace
