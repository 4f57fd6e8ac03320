#pragma once
// Where inside a pixel its samples go: correlated multi-jittered sampling
// (Kensler, "Correlated Multi-Jittered Sampling", Pixar 2013). The N samples
// of a pixel are stratified on an m x n grid (m n >= N) and, at once, in each
// axis alone (N strata), with the strata shuffled per pixel. A single
// sample sits at the pixel's centre, like the report's one ray per pixel.
#include <cmath>
#include <cstdint>
#include <glm/vec2.hpp>

#include "tracer/render/sample_stream.h"

namespace tracer {

// A permutation of [0, count) chosen by key: an invertible scramble of the
// next power of two's bits, walked until it lands inside (cycle walking).
inline uint32_t shuffled_index(uint32_t index, uint32_t count, uint64_t key) {
  if (count <= 1) return 0;
  uint32_t mask = count - 1;
  mask |= mask >> 1;
  mask |= mask >> 2;
  mask |= mask >> 4;
  mask |= mask >> 8;
  mask |= mask >> 16;
  const uint32_t k0 = uint32_t(key), k1 = uint32_t(key >> 32) | 1u;  // odd: invertible product
  uint32_t i = index;
  do {
    // Each step is a bijection on the masked bits: xor, odd multiply, xorshift.
    i = ((i ^ k0) * k1) & mask;
    i ^= i >> 3;
    i = (i * 0x2c1b3c6du) & mask;
    i ^= i >> 5;
    i = (i * (k0 | 1u)) & mask;
    i ^= i >> 2;
  } while (i >= count);
  return i;
}

// Sample s of count for the pixel keyed pixel_key, as an offset in [0, 1)^2
// from the pixel's corner. count == 1 gives the centre (0.5, 0.5).
inline glm::vec2 pixel_sample(uint32_t s, uint32_t count, uint64_t pixel_key) {
  if (count <= 1) return {0.5f, 0.5f};
  const uint32_t m = std::max(1u, uint32_t(std::sqrt(double(count))));
  const uint32_t n = (count + m - 1) / m;
  const uint32_t shuffled = shuffled_index(s, count, mix_bits(pixel_key ^ 0x1ull));
  const uint32_t sx = shuffled_index(shuffled % m, m, mix_bits(pixel_key ^ 0x2ull));
  const uint32_t sy = shuffled_index(shuffled / m, n, mix_bits(pixel_key ^ 0x3ull));
  const float jx = unit_float(mix_bits(pixel_key ^ (uint64_t(shuffled) << 32) ^ 0x4ull));
  const float jy = unit_float(mix_bits(pixel_key ^ (uint64_t(shuffled) << 32) ^ 0x5ull));
  // x: the fine strata of column sx; y: one of count strata.
  return {(float(sx) + (float(sy) + jx) / float(n)) / float(m),
          std::min((float(shuffled) + jy) / float(count), 0x1.fffffep-1f)};
}

// Sample s of count in progressive pass `pass` (RenderSettings::pass). Each
// pass has its own pattern (pattern_key() differs per pass); pass 0 is
// pixel_sample's, and at 1 sample a later pass is uniformly jittered, since
// the centre again would add nothing to the mean.
inline glm::vec2 pass_sample(uint32_t s, uint32_t count, int pass, uint64_t pixel_key) {
  if (pass == 0 || count > 1) return pixel_sample(s, count, pixel_key);
  return {unit_float(mix_bits(pixel_key ^ 0x6ull)), unit_float(mix_bits(pixel_key ^ 0x7ull))};
}

// Where the renderer puts sample `sample` of `count` of a pixel in a pass.
inline glm::vec2 render_sample(uint32_t seed, uint64_t pixel, int pass, uint32_t sample,
                               uint32_t count) {
  return pass_sample(sample, count, pass, pattern_key(seed, pixel, pass));
}

}  // namespace tracer
