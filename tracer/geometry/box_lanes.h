#pragma once
// Up to Width boxes in structure-of-arrays form, one lane per box, and the
// slab test of intersect_box() (aabb.h) on every lane in one pass of
// Width-wide arithmetic. The one layout of sibling boxes: an octree node's
// octants (child_boxes.h) and a wide BVH node's children (wide_bvh_collapse.h).
#include <cstdint>

#include "tracer/geometry/aabb.h"
#include "tracer/geometry/avx2.h"
#include "tracer/geometry/ray.h"

namespace tracer {

template <int Width>
struct alignas(Width * sizeof(float)) BoxLanes {
  static_assert(Width == 4 || Width == 8, "one SSE or one AVX register of lanes");
  static constexpr int kWidth = Width;
  float lo[3][Width];  // [axis][lane]
  float hi[3][Width];

  // Every lane an inverted box (lo = +inf, hi = -inf), which every ray misses.
  BoxLanes() {
    for (int axis = 0; axis < 3; ++axis)
      for (int lane = 0; lane < Width; ++lane) {
        lo[axis][lane] = kInfinity;
        hi[axis][lane] = -kInfinity;
      }
  }
  void set(int lane, const Aabb& box) {
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis][lane] = box.lo[axis];
      hi[axis][lane] = box.hi[axis];
    }
  }
  bool operator==(const BoxLanes&) const = default;
};

// One register of Width floats and the few operations the slab test needs,
// so the test below is written once for both widths.
template <int Width>
struct FloatLanes;

template <>
struct FloatLanes<8> {
  using type = __m256;
  static type broadcast(float x) { return _mm256_set1_ps(x); }
  static type load(const float* p) { return _mm256_load_ps(p); }
  static void store(float* p, type a) { _mm256_storeu_ps(p, a); }
  static type sub(type a, type b) { return _mm256_sub_ps(a, b); }
  static type mul(type a, type b) { return _mm256_mul_ps(a, b); }
  static type max(type a, type b) { return _mm256_max_ps(a, b); }
  static type min(type a, type b) { return _mm256_min_ps(a, b); }
  static uint32_t less_equal(type a, type b) {
    return uint32_t(_mm256_movemask_ps(_mm256_cmp_ps(a, b, _CMP_LE_OQ)));
  }
};

template <>
struct FloatLanes<4> {
  using type = __m128;
  static type broadcast(float x) { return _mm_set1_ps(x); }
  static type load(const float* p) { return _mm_load_ps(p); }
  static void store(float* p, type a) { _mm_storeu_ps(p, a); }
  static type sub(type a, type b) { return _mm_sub_ps(a, b); }
  static type mul(type a, type b) { return _mm_mul_ps(a, b); }
  static type max(type a, type b) { return _mm_max_ps(a, b); }
  static type min(type a, type b) { return _mm_min_ps(a, b); }
  static uint32_t less_equal(type a, type b) {
    return uint32_t(_mm_movemask_ps(_mm_cmp_ps(a, b, _CMP_LE_OQ)));
  }
};

// A ray's slab-test constants (RayBoxQuery), broadcast once per ray.
template <int Width>
struct RayBoxLanes {
  using Lanes = typename FloatLanes<Width>::type;
  RayBoxQuery scalar;
  Lanes origin[3];
  Lanes inv_direction[3];

  explicit RayBoxLanes(const Ray& ray) : scalar(ray) {
    for (int axis = 0; axis < 3; ++axis) {
      origin[axis] = FloatLanes<Width>::broadcast(scalar.origin[axis]);
      inv_direction[axis] = FloatLanes<Width>::broadcast(scalar.inv_direction[axis]);
    }
  }
};

// intersect_box() on every lane (Williams et al., "An Efficient and Robust
// Ray-Box Intersection Algorithm", JGT 2005), with the same operations and the
// same NaN rule: max/min return their second operand when either is NaN, as
// `a > b ? a : b` does, so a NaN distance never narrows the interval. Bit i is
// set when box i is entered within [t_min, t_max]; t_entry[i] is its entry then.
template <int Width>
inline uint32_t intersect_box_lanes(const BoxLanes<Width>& boxes, const RayBoxLanes<Width>& ray,
                                    float t_min, float t_max, float (&t_entry)[Width]) {
  using L = FloatLanes<Width>;
  typename L::type lo = L::broadcast(t_min);
  typename L::type hi = L::broadcast(t_max);
  for (int axis = 0; axis < 3; ++axis) {
    // The near plane by the sign of the direction, as intersect_box() picks it.
    const bool negative = ray.scalar.negative[axis];
    const typename L::type near_plane = L::load(negative ? boxes.hi[axis] : boxes.lo[axis]);
    const typename L::type far_plane = L::load(negative ? boxes.lo[axis] : boxes.hi[axis]);
    const typename L::type t_near =
        L::mul(L::sub(near_plane, ray.origin[axis]), ray.inv_direction[axis]);
    const typename L::type t_far =
        L::mul(L::sub(far_plane, ray.origin[axis]), ray.inv_direction[axis]);
    lo = L::max(t_near, lo);
    hi = L::min(t_far, hi);
  }
  L::store(t_entry, lo);
  return L::less_equal(lo, hi);
}

}  // namespace tracer
