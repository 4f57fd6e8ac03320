#include "tracer/scene/distinct_triangles.h"

#include <array>
#include <bit>
#include <cstring>

namespace tracer {

namespace {

using CornerBits = std::array<uint32_t, 9>;  // bit patterns: -0 and 0 differ, as they may in a hit

CornerBits corner_bits(const Scene& scene, uint32_t id) {
  CornerBits bits;
  for (int corner = 0; corner < 3; ++corner) {
    const glm::vec3 p = scene.vertex(id, corner);
    std::memcpy(&bits[size_t(corner) * 3], &p, sizeof(p));
  }
  return bits;
}

uint64_t hash_bits(const CornerBits& bits) {
  uint64_t h = 0x9E3779B97F4A7C15ull;
  for (uint32_t word : bits) {
    h ^= word;
    h *= 0xFF51AFD7ED558CCDull;  // MurmurHash3's fmix constant
    h ^= h >> 32;
  }
  return h;
}

}  // namespace

std::vector<uint32_t> distinct_triangles(const Scene& scene) {
  const auto n = uint32_t(scene.triangle_count());
  std::vector<uint32_t> distinct;
  distinct.reserve(n);
  // Open addressing over ids, at most half full. Ids come in increasing
  // order, so the first of a set of copies is the one kept. A sort would do
  // the same in O(n log n); this keeps the SAH build's 1.3 ms target on
  // CornellBox-Water.
  constexpr uint32_t kEmpty = UINT32_MAX;
  const size_t slots = std::bit_ceil(size_t(n) * 2 + 2);
  std::vector<uint32_t> table(slots, kEmpty);
  for (uint32_t id = 0; id < n; ++id) {
    const CornerBits bits = corner_bits(scene, id);
    size_t slot = size_t(hash_bits(bits)) & (slots - 1);
    bool copy = false;
    while (table[slot] != kEmpty) {
      if (corner_bits(scene, table[slot]) == bits) {
        copy = true;
        break;
      }
      slot = (slot + 1) & (slots - 1);
    }
    if (copy) continue;
    table[slot] = id;
    distinct.push_back(id);
  }
  return distinct;
}

}  // namespace tracer
