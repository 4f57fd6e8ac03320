#include "tracer/geometry/triangle_intersect8.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <glm/vec3.hpp>
#include <random>
#include <vector>

namespace tracer {
namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Triangles ids[0 .. count) in lanes 0 .. count - 1, the other lanes a zero
// triangle, as a leaf's rows are padded (leaf_triangles.h).
TriangleLanes8 load_lanes(const uint32_t* ids, int count, const std::vector<glm::vec3>& v0,
                          const std::vector<glm::vec3>& e1, const std::vector<glm::vec3>& e2) {
  alignas(32) float rows[9][8] = {};
  for (int i = 0; i < count; ++i)
    for (int axis = 0; axis < 3; ++axis) {
      rows[0 + axis][i] = v0[ids[i]][axis];
      rows[3 + axis][i] = e1[ids[i]][axis];
      rows[6 + axis][i] = e2[ids[i]][axis];
    }
  TriangleLanes8 lanes;
  for (int axis = 0; axis < 3; ++axis) {
    lanes.v0[axis] = _mm256_load_ps(rows[0 + axis]);
    lanes.e1[axis] = _mm256_load_ps(rows[3 + axis]);
    lanes.e2[axis] = _mm256_load_ps(rows[6 + axis]);
  }
  return lanes;
}

// The 8-wide test must agree with the scalar one lane for lane, bit for bit:
// the trees' leaves use it, the brute-force stages do not, and their images
// must match.
TEST(TriangleIntersect8, EqualsScalarBitForBit) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f);
  const auto point = [&] {
    return glm::vec3(coordinate(random), coordinate(random), coordinate(random));
  };
  std::vector<glm::vec3> v0, e1, e2;
  for (int i = 0; i < 64; ++i) {
    v0.push_back(point());
    e1.push_back(point());
    e2.push_back(i % 16 == 0 ? 2.0f * e1.back() : point());  // some degenerate ones
  }
  int hits = 0;
  for (int r = 0; r < 2000; ++r) {
    Ray ray;
    ray.origin = 3.0f * point();
    ray.direction = point();
    if (r % 50 == 0) ray.direction.x = 0.0f;
    if (r % 70 == 0) ray.direction.y = -0.0f;
    for (int count = 1; count <= 8; ++count) {
      uint32_t ids[8];
      for (int i = 0; i < count; ++i) ids[i] = uint32_t((r * 13 + i * 7) % 64);
      TriangleHits8 wide;
      const uint32_t mask = intersect_lanes(ray, load_lanes(ids, count, v0, e1, e2), wide);
      EXPECT_EQ(mask >> count, 0u) << "zero (padding) triangles must not hit";
      for (int i = 0; i < count; ++i) {
        TriangleHit h{};
        const bool scalar = intersect_triangle(ray, v0[ids[i]], e1[ids[i]], e2[ids[i]], h);
        ASSERT_EQ(scalar, bool(mask >> i & 1)) << "ray " << r << " lane " << i;
        if (!scalar) continue;
        ++hits;
        EXPECT_TRUE(same_bits(h.t, wide.t[i]) && same_bits(h.u, wide.u[i]) &&
                    same_bits(h.v, wide.v[i]))
            << std::hexfloat << "ray " << r << " lane " << i << ": t " << h.t << " vs "
            << wide.t[i];
      }
    }
  }
  EXPECT_GT(hits, 100);  // enough hits to have compared t, u and v
}

}  // namespace
}  // namespace tracer
