#pragma once
// The boxes of up to 8 sibling nodes in structure-of-arrays form, so one pass
// of 8-wide arithmetic tests a ray against all of them (the compiler turns the
// loop below into AVX on this machine). Unused lanes hold an inverted box
// (lo = +inf, hi = -inf), which every ray misses.
#include <cstdint>

#include "tracer/aabb.h"

namespace tracer {

struct alignas(32) ChildBoxes {
  static constexpr int kWidth = 8;
  float lo[3][kWidth];
  float hi[3][kWidth];

  ChildBoxes() {
    for (int axis = 0; axis < 3; ++axis)
      for (int i = 0; i < kWidth; ++i) {
        lo[axis][i] = kInfinity;
        hi[axis][i] = -kInfinity;
      }
  }
  void set(int lane, const Aabb& box) {
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis][lane] = box.lo[axis];
      hi[axis][lane] = box.hi[axis];
    }
  }
};

// The same slab test as intersect_box(), lane by lane: same operations, same
// NaN behaviour. Returns a bit mask of the lanes hit; t_entry[i] is valid for them.
inline uint32_t intersect_child_boxes(const ChildBoxes& boxes, const RayBoxQuery& q, float t_min,
                                      float t_max, float (&t_entry)[ChildBoxes::kWidth]) {
  const float* near_plane[3];
  const float* far_plane[3];
  for (int axis = 0; axis < 3; ++axis) {
    near_plane[axis] = q.negative[axis] ? boxes.hi[axis] : boxes.lo[axis];
    far_plane[axis] = q.negative[axis] ? boxes.lo[axis] : boxes.hi[axis];
  }
  float t_exit[ChildBoxes::kWidth];
  for (int i = 0; i < ChildBoxes::kWidth; ++i) {
    float lo = t_min;
    float hi = t_max;
    for (int axis = 0; axis < 3; ++axis) {
      const float t_near = (near_plane[axis][i] - q.origin[axis]) * q.inv_direction[axis];
      const float t_far = (far_plane[axis][i] - q.origin[axis]) * q.inv_direction[axis];
      lo = t_near > lo ? t_near : lo;
      hi = t_far < hi ? t_far : hi;
    }
    t_entry[i] = lo;
    t_exit[i] = hi;
  }
  uint32_t mask = 0;
  for (int i = 0; i < ChildBoxes::kWidth; ++i) mask |= uint32_t(t_entry[i] <= t_exit[i]) << i;
  return mask;
}

}  // namespace tracer
