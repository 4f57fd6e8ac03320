// Quantised child boxes (quantised_box_lanes.h) must hold their float boxes
// as the traversal dequantises them, for random and adversarial boxes: huge
// and tiny coordinates, flat boxes, boxes at 1e30 and at the float range's
// ends, negative zero. The SIMD dequantisation must be the scalar one bit for
// bit, and the quantised slab test must enter every box the float one enters.
#include "tracer/geometry/quantised_box_lanes.h"

#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <random>
#include <string>
#include <vector>

#include "tracer/geometry/aabb.h"
#include "tracer/geometry/box_lanes.h"

namespace tracer {
namespace {

template <int Width>
void expect_holds(const std::vector<Aabb>& boxes, const std::string& what) {
  SCOPED_TRACE(what + " width " + std::to_string(Width));
  ASSERT_LE(int(boxes.size()), Width);
  QuantisedBoxLanes<Width> lanes;
  lanes.set(boxes.data(), int(boxes.size()));
  EXPECT_EQ(lanes.used, (1u << boxes.size()) - 1u);
  const BoxLanes<Width> simd = lanes.dequantised();
  for (int lane = 0; lane < Width; ++lane) {
    const Aabb box = lanes.lane_box(lane);
    if (lane >= int(boxes.size())) {
      EXPECT_TRUE(box.empty()) << "unused lane " << lane;
      EXPECT_EQ(simd.lo[0][lane], kInfinity);
      continue;
    }
    EXPECT_TRUE(box.contains(boxes[lane]))
        << "lane " << lane << ": dequantised (" << box.lo.x << " " << box.lo.y << " " << box.lo.z
        << ")-(" << box.hi.x << " " << box.hi.y << " " << box.hi.z << ") misses ("
        << boxes[lane].lo.x << " " << boxes[lane].lo.y << " " << boxes[lane].lo.z << ")-("
        << boxes[lane].hi.x << " " << boxes[lane].hi.y << " " << boxes[lane].hi.z << ")";
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_EQ(std::bit_cast<uint32_t>(simd.lo[axis][lane]), std::bit_cast<uint32_t>(box.lo[axis]))
          << "SIMD lo, lane " << lane << " axis " << axis;
      EXPECT_EQ(std::bit_cast<uint32_t>(simd.hi[axis][lane]), std::bit_cast<uint32_t>(box.hi[axis]))
          << "SIMD hi, lane " << lane << " axis " << axis;
    }
  }
}

template <int Width>
void expect_holds_random(uint32_t seed, float scale, float offset) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int n = 0; n < 300; ++n) {
    std::vector<Aabb> boxes;
    const int count = 1 + n % Width;
    for (int lane = 0; lane < count; ++lane) {
      glm::vec3 a, b;
      for (int axis = 0; axis < 3; ++axis) {
        a[axis] = offset + scale * unit(random);
        b[axis] = offset + scale * unit(random);
      }
      Aabb box{glm::min(a, b), glm::max(a, b)};
      if (lane % 3 == 1) box.hi.y = box.lo.y;  // flat
      boxes.push_back(box);
    }
    expect_holds<Width>(boxes, "random, scale " + std::to_string(scale) + " offset " +
                                   std::to_string(offset) + " #" + std::to_string(n));
  }
}

TEST(QuantisedBoxLanes, SizeIsAByteAPlane) {
  EXPECT_EQ(sizeof(QuantisedBoxLanes<8>), 64u);
  EXPECT_EQ(sizeof(QuantisedBoxLanes<4>), 40u);
}

TEST(QuantisedBoxLanes, RandomBoxesAreHeld) {
  const float scales[] = {1.0f, 1e-30f, 1e-5f, 1e5f, 1e30f, 1e37f};
  const float offsets[] = {0.0f, 1.0f, -1e4f, 1e30f, -1e30f};
  uint32_t seed = 1;
  for (const float scale : scales)
    for (const float offset : offsets) {
      expect_holds_random<4>(seed, scale, offset);
      expect_holds_random<8>(seed++, scale, offset);
    }
}

TEST(QuantisedBoxLanes, AdversarialBoxesAreHeld) {
  const float big = FLT_MAX;
  const float tiny = FLT_MIN;
  const float denormal = std::nextafter(0.0f, 1.0f);
  const std::vector<std::pair<std::string, std::vector<Aabb>>> cases = {
      {"one point", {{glm::vec3(0.5f), glm::vec3(0.5f)}}},
      {"negative zero",
       {{glm::vec3(-0.0f), glm::vec3(-0.0f)}, {glm::vec3(-0.0f), glm::vec3(0.0f)}}},
      {"zero and negative zero",
       {{glm::vec3(0.0f), glm::vec3(0.0f)}, {glm::vec3(-0.0f), glm::vec3(-0.0f)}}},
      {"at 1e30, flat",
       {{glm::vec3(1e30f), glm::vec3(1e30f)}, {glm::vec3(1e30f), glm::vec3(1e30f)}}},
      {"at 1e30, one ulp",
       {{glm::vec3(1e30f), glm::vec3(1e30f)},
        {glm::vec3(std::nextafter(1e30f, 2e30f)), glm::vec3(std::nextafter(1e30f, 2e30f))}}},
      {"at 1e30, a unit wide",
       {{glm::vec3(1e30f), glm::vec3(1e30f)}, {glm::vec3(-1.0f), glm::vec3(1.0f)}}},
      {"the float range",
       {{glm::vec3(-big), glm::vec3(-big)},
        {glm::vec3(big), glm::vec3(big)},
        {glm::vec3(-big), glm::vec3(big)}}},
      {"the float range's ends, flat",
       {{glm::vec3(big), glm::vec3(big)}, {glm::vec3(-big), glm::vec3(-big)}}},
      {"denormals",
       {{glm::vec3(0.0f), glm::vec3(denormal)}, {glm::vec3(-denormal), glm::vec3(tiny)}}},
      {"tiny beside huge",
       {{glm::vec3(tiny), glm::vec3(2.0f * tiny)}, {glm::vec3(1e20f), glm::vec3(1e20f)}}},
      {"thin slivers",
       {{glm::vec3(1.0f), glm::vec3(std::nextafter(1.0f, 2.0f))},
        {glm::vec3(std::nextafter(1.0f, 0.0f)), glm::vec3(1.0f)},
        {glm::vec3(0.0f), glm::vec3(1e-7f)},
        {glm::vec3(0.9999999f), glm::vec3(1.0000001f)}}},
      {"eight flat boxes",
       {{glm::vec3(0, 0, 0), glm::vec3(1, 0, 1)},
        {glm::vec3(0, 1, 0), glm::vec3(1, 1, 1)},
        {glm::vec3(0, 0, 0), glm::vec3(0, 1, 1)},
        {glm::vec3(1, 0, 0), glm::vec3(1, 1, 1)},
        {glm::vec3(0, 0, 0), glm::vec3(1, 1, 0)},
        {glm::vec3(0, 0, 1), glm::vec3(1, 1, 1)},
        {glm::vec3(0.3f), glm::vec3(0.3f)},
        {glm::vec3(-3.0f, 1e-3f, 7.0f), glm::vec3(3.0f, 1e-3f, 7.0f)}}},
  };
  for (const auto& [what, boxes] : cases) {
    if (boxes.size() <= 4) expect_holds<4>(boxes, what);
    expect_holds<8>(boxes, what);
  }
}

TEST(QuantisedBoxLanes, RefusesBoxesItCannotHold) {
  QuantisedBoxLanes<8> lanes;
  const Aabb empty;
  EXPECT_THROW(lanes.set(&empty, 1), std::logic_error);
  const Aabb infinite{glm::vec3(0.0f), glm::vec3(kInfinity)};
  EXPECT_THROW(lanes.set(&infinite, 1), std::logic_error);
}

// The slab test on the dequantised lanes enters whatever the float boxes'
// test enters, no later, over random rays (axis-aligned of either zero sign
// too): culling by the quantised boxes never loses a hit.
template <int Width>
void expect_enters_float_boxes(uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const auto point = [&] { return glm::vec3(unit(random), unit(random), unit(random)); };
  int entered = 0;
  for (int n = 0; n < 200; ++n) {
    Aabb boxes[Width];
    BoxLanes<Width> exact;
    for (int lane = 0; lane < Width; ++lane) {
      const glm::vec3 a = point(), b = point();
      boxes[lane] = {glm::min(a, b), glm::max(a, b)};
      if (lane % 3 == 1) boxes[lane].hi.z = boxes[lane].lo.z;  // flat
      exact.set(lane, boxes[lane]);
    }
    QuantisedBoxLanes<Width> quantised;
    quantised.set(boxes, Width);
    for (int r = 0; r < 30; ++r) {
      Ray ray;
      ray.origin = 2.0f * point();
      ray.direction = point();
      if (r % 5 == 0) ray.direction[r % 3] = (r % 2 == 0) ? 0.0f : -0.0f;
      if (r % 7 == 0) ray.origin[r % 3] = boxes[r % Width].lo[r % 3];  // on a plane
      const RayBoxLanes<Width> query(ray);
      float t_exact[Width], t_quantised[Width];
      const uint32_t hit_exact = intersect_box_lanes(exact, query, 0.0f, 10.0f, t_exact);
      const uint32_t hit_quantised =
          intersect_box_lanes(quantised, query, 0.0f, 10.0f, t_quantised);
      EXPECT_EQ(hit_exact & ~hit_quantised, 0u) << "a float box entered, its quantised one missed";
      for (int lane = 0; lane < Width; ++lane)
        if (hit_exact >> lane & 1u) {
          ++entered;
          EXPECT_LE(t_quantised[lane], t_exact[lane]) << "entered later than the float box";
        }
    }
  }
  EXPECT_GT(entered, 300);
}

TEST(QuantisedBoxLanes, EntersEveryBoxTheFloatTestEnters) {
  expect_enters_float_boxes<4>(11);
  expect_enters_float_boxes<8>(12);
}

}  // namespace
}  // namespace tracer
