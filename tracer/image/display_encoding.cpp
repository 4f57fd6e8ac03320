#include "tracer/image/display_encoding.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace tracer {

uint8_t encode_channel_by_pow(float linear) {
  const float c = std::isnan(linear) ? 0.0f : std::clamp(linear, 0.0f, 1.0f);
  return uint8_t(std::pow(c, 1.0f / 2.2f) * 255.0f + 0.5f);
}

namespace display_encoding {
namespace {

// The formula is monotonic on [0, 1], whose floats are ordered as their bit
// patterns: each threshold is a binary search over those patterns.
std::array<float, 257> thresholds() {
  std::array<float, 257> t{};
  t[0] = -std::numeric_limits<float>::infinity();
  t[256] = std::numeric_limits<float>::infinity();
  const uint32_t one = std::bit_cast<uint32_t>(1.0f);  // encodes to 255
  for (unsigned k = 1; k < 256; ++k) {
    uint32_t lo = 0, hi = one;  // the least pattern with a byte >= k is in [lo, hi]
    while (lo < hi) {
      const uint32_t mid = lo + (hi - lo) / 2;
      if (encode_channel_by_pow(std::bit_cast<float>(mid)) >= k)
        hi = mid;
      else
        lo = mid + 1;
    }
    t[k] = std::bit_cast<float>(lo);
  }
  return t;
}

std::array<uint8_t, kBuckets> bucket_bytes() {
  std::array<uint8_t, kBuckets> bytes{};
  for (uint32_t b = 0; b < kBuckets; ++b)
    bytes[b] = encode_channel_by_pow(std::bit_cast<float>(b << 16));
  return bytes;
}

}  // namespace

const std::array<float, 257> kThresholds = thresholds();
const std::array<uint8_t, kBuckets> kBucketByte = bucket_bytes();

}  // namespace display_encoding
}  // namespace tracer
