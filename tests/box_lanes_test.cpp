// The slab test on box lanes (box_lanes.h), which the octree and the wide BVH
// both use, must be intersect_box() (aabb.h) lane for lane, bit for bit: the
// same hit or miss and the same entry distance, for either width, including
// the NaN cases (a ray parallel to a slab starting on its plane), axis-aligned
// rays of either zero sign, and the inverted boxes of unused lanes.
#include "tracer/geometry/box_lanes.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <random>
#include <vector>

#include "tracer/geometry/aabb.h"

namespace tracer {
namespace {

template <int Width>
void expect_scalar_answers(uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const auto point = [&] { return glm::vec3(unit(random), unit(random), unit(random)); };
  int hits = 0, nan_cases = 0;
  for (int n = 0; n < 400; ++n) {
    Aabb boxes[Width];
    BoxLanes<Width> lanes;
    for (int lane = 0; lane < Width; ++lane) {
      if ((n + lane) % 5 == 4) continue;  // unused: the inverted box of the constructor
      const glm::vec3 a = point(), b = point();
      boxes[lane] = {glm::min(a, b), glm::max(a, b)};
      if (lane % 3 == 1) boxes[lane].hi.y = boxes[lane].lo.y;  // flat
      lanes.set(lane, boxes[lane]);
    }
    for (int r = 0; r < 20; ++r) {
      Ray ray;
      ray.origin = 2.0f * point();
      ray.direction = point() - ray.origin;
      if (r % 4 == 1) ray.direction.x = r % 8 == 1 ? 0.0f : -0.0f;
      if (r % 6 == 2) {  // parallel to a slab, starting on its plane: 0 * inf = NaN
        const int lane = r % Width;
        ray.direction.z = 0.0f;
        ray.origin.z = lanes.lo[2][lane];
        nan_cases += lanes.lo[2][lane] != kInfinity;
      }
      ray.t_min = r % 3 == 0 ? 0.25f : 0.0f;
      ray.t_max = r % 5 == 0 ? 1.5f : kInfinity;
      float t_entry[Width];
      const uint32_t mask =
          intersect_box_lanes(lanes, RayBoxLanes<Width>(ray), ray.t_min, ray.t_max, t_entry);
      EXPECT_EQ(mask >> Width, 0u);
      for (int lane = 0; lane < Width; ++lane) {
        float t_scalar;
        const bool hit =
            intersect_box(boxes[lane], RayBoxQuery(ray), ray.t_min, ray.t_max, t_scalar);
        ASSERT_EQ(bool(mask >> lane & 1), hit)
            << "box set " << n << " ray " << r << " lane " << lane;
        EXPECT_EQ(std::bit_cast<uint32_t>(t_entry[lane]), std::bit_cast<uint32_t>(t_scalar))
            << std::hexfloat << "box set " << n << " ray " << r << " lane " << lane << ": "
            << t_entry[lane] << " vs " << t_scalar;
        hits += hit;
      }
    }
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(nan_cases, 100);
}

TEST(BoxLanes, EightLanesEqualTheScalarSlabTestBitForBit) { expect_scalar_answers<8>(3); }
TEST(BoxLanes, FourLanesEqualTheScalarSlabTestBitForBit) { expect_scalar_answers<4>(4); }

TEST(BoxLanes, UnusedLanesAreNeverEntered) {
  const BoxLanes<8> empty;
  for (const glm::vec3 direction : {glm::vec3(1.0f, 2.0f, 3.0f), glm::vec3(0.0f, -0.0f, -1.0f)}) {
    const Ray ray{{0.0f, 0.0f, 0.0f}, direction, 0.0f, kInfinity};
    float t_entry[8];
    EXPECT_EQ(intersect_box_lanes(empty, RayBoxLanes<8>(ray), 0.0f, kInfinity, t_entry), 0u);
  }
}

}  // namespace
}  // namespace tracer
