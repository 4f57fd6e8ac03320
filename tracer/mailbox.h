#pragma once
// A per-ray memory of the last few triangles tested. The octree files a
// triangle in every leaf it overlaps, so a ray crossing several leaves meets
// the same triangle again; testing it again would give the same answer, so
// skipping it changes no result (Amanatides & Woo 1987 call this mailboxing).
#include <cstdint>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "tracer/ray.h"

namespace tracer {

class Mailbox {
 public:
  static constexpr int kSize = 8;

  // True if `id` was recorded already; otherwise records it (oldest out).
  bool seen(uint32_t id) {
#if defined(__AVX2__)
    const __m256i ids = _mm256_load_si256(reinterpret_cast<const __m256i*>(ids_));
    if (_mm256_movemask_epi8(_mm256_cmpeq_epi32(ids, _mm256_set1_epi32(int(id)))) != 0)
      return true;
#else
    for (uint32_t recorded : ids_)
      if (recorded == id) return true;
#endif
    ids_[next_] = id;
    next_ = (next_ + 1) % kSize;
    return false;
  }

 private:
  alignas(32) uint32_t ids_[kSize] = {kNoTriangle, kNoTriangle, kNoTriangle, kNoTriangle,
                                      kNoTriangle, kNoTriangle, kNoTriangle, kNoTriangle};
  int next_ = 0;
};

}  // namespace tracer
