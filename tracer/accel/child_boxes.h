#pragma once
// The boxes of up to 8 sibling nodes in structure-of-arrays form, so one pass
// of 8-wide arithmetic tests a ray against all of them. An octree node puts
// each child in the lane of its octant; unused lanes hold an inverted box
// (lo = +inf, hi = -inf), which every ray misses.
#include <cstdint>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "tracer/geometry/aabb.h"

namespace tracer {

struct alignas(32) ChildBoxes {
  static constexpr int kWidth = 8;
  float planes[2][3][kWidth];  // [0: lo, 1: hi][axis][lane]
  uint32_t occupied = 0;       // bit per lane that holds a box

  ChildBoxes() {
    for (int axis = 0; axis < 3; ++axis)
      for (int i = 0; i < kWidth; ++i) {
        planes[0][axis][i] = kInfinity;
        planes[1][axis][i] = -kInfinity;
      }
  }
  void set(int lane, const Aabb& box) {
    occupied |= 1u << lane;
    for (int axis = 0; axis < 3; ++axis) {
      planes[0][axis][lane] = box.lo[axis];
      planes[1][axis][lane] = box.hi[axis];
    }
  }
};

// The slab test of intersect_box(), lane by lane, with the same operations and
// the same NaN rule (a NaN distance never narrows the interval: max/min keep
// their second operand when either is NaN, as `a > b ? a : b` does). Returns a
// bit mask of the lanes hit; t_entry[i] is valid for those lanes.
inline uint32_t intersect_child_boxes(const ChildBoxes& boxes, const RayBoxQuery& q, float t_min,
                                      float t_max, float (&t_entry)[ChildBoxes::kWidth]) {
#if defined(__AVX__)
  __m256 lo = _mm256_set1_ps(t_min);
  __m256 hi = _mm256_set1_ps(t_max);
  for (int axis = 0; axis < 3; ++axis) {
    const int near_side = q.negative[axis] ? 1 : 0;
    const __m256 origin = _mm256_set1_ps(q.origin[axis]);
    const __m256 inv = _mm256_set1_ps(q.inv_direction[axis]);
    const __m256 near_plane = _mm256_load_ps(boxes.planes[near_side][axis]);
    const __m256 far_plane = _mm256_load_ps(boxes.planes[1 - near_side][axis]);
    const __m256 t_near = _mm256_mul_ps(_mm256_sub_ps(near_plane, origin), inv);
    const __m256 t_far = _mm256_mul_ps(_mm256_sub_ps(far_plane, origin), inv);
    lo = _mm256_max_ps(t_near, lo);
    hi = _mm256_min_ps(t_far, hi);
  }
  _mm256_storeu_ps(t_entry, lo);
  return uint32_t(_mm256_movemask_ps(_mm256_cmp_ps(lo, hi, _CMP_LE_OQ)));
#else
  uint32_t mask = 0;
  for (int i = 0; i < ChildBoxes::kWidth; ++i) {
    float lo = t_min;
    float hi = t_max;
    for (int axis = 0; axis < 3; ++axis) {
      const int near_side = q.negative[axis] ? 1 : 0;
      const float t_near =
          (boxes.planes[near_side][axis][i] - q.origin[axis]) * q.inv_direction[axis];
      const float t_far =
          (boxes.planes[1 - near_side][axis][i] - q.origin[axis]) * q.inv_direction[axis];
      lo = t_near > lo ? t_near : lo;
      hi = t_far < hi ? t_far : hi;
    }
    t_entry[i] = lo;
    mask |= uint32_t(lo <= hi) << i;
  }
  return mask;
#endif
}

}  // namespace tracer
