#pragma once
// Linear radiance to the 8-bit value a frame stores: clamped to [0, 1],
// gamma 1/2.2, rounded; NaN is black (encode_channel_by_pow, the formula).
// A frame encodes three channels a pixel, and std::pow there was a sizeable
// share of a wide frame (docs/figures/2026-12-16-frame-breakdown.md), so
// encode_channel finds the byte among the 255 thresholds where the formula
// steps up instead: 8 branch-free compares. The thresholds are computed once
// from the formula itself, so every float gets the formula's byte exactly
// (tests/display_encoding_test.cpp checks every float near each threshold).
#include <array>
#include <cstdint>

namespace tracer {

// The formula: std::pow(clamp(linear, 0, 1), 1 / 2.2) * 255 + 0.5, truncated.
uint8_t encode_channel_by_pow(float linear);

namespace display_encoding {
// kThresholds[k] (k >= 1): the least float that encodes to k or more;
// kThresholds[0] is -inf, below every input.
extern const std::array<float, 256> kThresholds;
}  // namespace display_encoding

// encode_channel_by_pow(linear), bit for bit: the greatest k with linear >=
// kThresholds[k]. NaN compares false everywhere and gives 0, as the formula does.
inline uint8_t encode_channel(float linear) {
  const float* thresholds = display_encoding::kThresholds.data();
  unsigned k = 0;
  for (unsigned step = 128; step > 0; step >>= 1) k += linear >= thresholds[k + step] ? step : 0u;
  return uint8_t(k);
}

}  // namespace tracer
