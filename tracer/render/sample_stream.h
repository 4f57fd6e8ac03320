#pragma once
// Random numbers that depend only on (seed, pixel, sample, dimension), never
// on which thread asks or when: any thread count renders the same image
// (STYLE.md point 7). A path draws its numbers in a fixed order, so the
// dimension counter is part of the path, not of the thread.
#include <cstdint>

namespace tracer {

// SplitMix64's finaliser (Steele, Lea, Flood 2014): a bijection on 64 bits
// that scrambles every input bit into every output bit.
inline uint64_t mix_bits(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// [0, 1) from the top 24 bits: every value is exact in a float.
inline float unit_float(uint64_t bits) { return float(bits >> 40) * 0x1.0p-24f; }

// The key of one pixel's sample pattern in one progressive pass: the same for
// all of the pass's samples, so pixel_sample() stratifies them together (a
// key per sample would shuffle each against a different permutation).
inline uint64_t pattern_key(uint32_t seed, uint64_t pixel, int pass) {
  return mix_bits(mix_bits(mix_bits(seed) ^ pixel) ^ (0x5a3c000000000000ull + uint64_t(pass)));
}

class SampleStream {
 public:
  SampleStream(uint32_t seed, uint64_t pixel, uint32_t sample)
      : key_(mix_bits(mix_bits(mix_bits(seed) ^ pixel) ^ sample)) {}
  // The next number of this path, uniform in [0, 1).
  float next() { return unit_float(mix_bits(key_ + 0x9e3779b97f4a7c15ull * ++dimension_)); }
  uint64_t key() const { return key_; }

 private:
  uint64_t key_;
  uint64_t dimension_ = 0;
};

}  // namespace tracer
