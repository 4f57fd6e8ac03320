#pragma once
// Linear radiance to the 8-bit value a frame stores: clamped to [0, 1],
// gamma 1/2.2, rounded; NaN is black (encode_channel_by_pow, the formula).
// A frame encodes three channels a pixel, and std::pow there was a sizeable
// share of a wide frame (docs/figures/2026-12-16-frame-breakdown.md), so
// encode_channel reads the byte from a table instead: indexed by the top 16
// bits of the clamped float (sign, exponent, 7 bits of mantissa), each entry
// the formula's byte at the bucket's least float, and one compare with the
// next threshold (the least float of the next byte) inside the bucket. A
// bucket spans under one step of the byte (0.91 at most, near 1), so one
// compare settles it. Table and thresholds are computed once from the
// formula itself, so every float gets the formula's byte exactly
// (tests/display_encoding_test.cpp checks every float near each threshold).
#include <array>
#include <bit>
#include <cstdint>

namespace tracer {

// The formula: std::pow(clamp(linear, 0, 1), 1 / 2.2) * 255 + 0.5, truncated.
uint8_t encode_channel_by_pow(float linear);

namespace display_encoding {
// kThresholds[k] (1 <= k <= 255): the least float that encodes to k or
// more; kThresholds[0] is -inf and kThresholds[256] +inf.
extern const std::array<float, 257> kThresholds;
// kBucketByte[bits >> 16] for the floats of [0, 1]: the byte of the least
// float with those top bits.
inline constexpr uint32_t kBuckets = (0x3F800000u >> 16) + 1;  // up to 1.0f
extern const std::array<uint8_t, kBuckets> kBucketByte;
}  // namespace display_encoding

// encode_channel_by_pow(linear), bit for bit. NaN fails both compares of the
// clamp and is 0, as in the formula.
inline uint8_t encode_channel(float linear) {
  const float c = linear > 0.0f ? (linear < 1.0f ? linear : 1.0f) : 0.0f;
  const uint32_t k = display_encoding::kBucketByte[std::bit_cast<uint32_t>(c) >> 16];
  return uint8_t(k + (c >= display_encoding::kThresholds[k + 1] ? 1u : 0u));
}

}  // namespace tracer
