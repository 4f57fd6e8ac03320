#pragma once
// Up to Width child boxes compressed to 8 bits a plane (Ylitie, Karras &
// Laine, "Efficient Incoherent Ray Traversal on GPUs through Compressed Wide
// BVHs", HPG 2017; Benthin et al., "Compressed-Leaf Bounding Volume
// Hierarchies", HPG 2018): per axis an origin and a power-of-two scale, and
// per lane and axis a byte lo and a byte hi, so a plane is
//   fma(float(q), scale, origin)
// (one rounding, the same in the build's scalar std::fma and the traversal's
// _mm256_fmadd_ps). The build rounds lo down and hi up and then checks each
// plane with that arithmetic, bumping a byte until the dequantised box holds
// the float box: the slab test is monotone in the planes, so a ray that
// enters the float box within [t_min, t_max] enters the dequantised one, and
// culling by it stays exact (it only visits a little more).
//
// A wide BVH node's child boxes (wide_bvh_collapse.h): 16 + 6 * Width bytes,
// 64 for Width 8, where the float lanes (box_lanes.h) take 192.
#include <cstdint>
#include <cstring>

#include "tracer/geometry/aabb.h"
#include "tracer/geometry/avx2.h"
#include "tracer/geometry/box_lanes.h"
#include "tracer/geometry/ray.h"

namespace tracer {

template <int Width>
struct QuantisedBoxLanes {
  static_assert(Width == 4 || Width == 8, "one SSE or one AVX register of lanes");
  static constexpr int kWidth = Width;
  float origin[3] = {0.0f, 0.0f, 0.0f};  // per axis: the planes' least value, byte 0
  // Per axis the scale's IEEE exponent field (1..254), so the scale is a
  // normal power of two, 2^(field - 127), and float(q) * scale is exact.
  uint8_t scale_exponent[3] = {127, 127, 127};
  uint8_t used = 0;           // bit per lane that holds a box; the other lanes are misses
  uint8_t lo[3][Width] = {};  // [axis][lane]
  uint8_t hi[3][Width] = {};

  // boxes[0 .. count) into lanes 0 .. count - 1, each held by its
  // dequantised box (checked plane by plane); count at most Width, every box
  // finite and not empty.
  void set(const Aabb* boxes, int count);

  float scale(int axis) const;
  // The planes as the traversal computes them.
  float lo_plane(int axis, int lane) const;
  float hi_plane(int axis, int lane) const;
  // Lane `lane`'s dequantised box (empty for an unused lane).
  Aabb lane_box(int lane) const;
  // Every lane dequantised, unused lanes inverted (lo = +inf, hi = -inf), for
  // a kernel that then reads them lane by lane (the wide BVH's packets).
  BoxLanes<Width> dequantised() const;

  bool operator==(const QuantisedBoxLanes&) const = default;
};
static_assert(sizeof(QuantisedBoxLanes<8>) == 64 && sizeof(QuantisedBoxLanes<4>) == 40);

// The register of Width bytes as floats, and one dequantising fma.
template <int Width>
struct ByteLanes;

template <>
struct ByteLanes<8> {
  static __m256 load(const uint8_t* q) {
    return _mm256_cvtepi32_ps(
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(q))));
  }
  static __m256 fmadd(__m256 a, __m256 b, __m256 c) { return _mm256_fmadd_ps(a, b, c); }
};

template <>
struct ByteLanes<4> {
  static __m128 load(const uint8_t* q) {
    int32_t bytes;
    std::memcpy(&bytes, q, sizeof(bytes));
    return _mm_cvtepi32_ps(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(bytes)));
  }
  static __m128 fmadd(__m128 a, __m128 b, __m128 c) { return _mm_fmadd_ps(a, b, c); }
};

template <int Width>
inline float QuantisedBoxLanes<Width>::scale(int axis) const {
  const uint32_t bits = uint32_t(scale_exponent[axis]) << 23;
  float s;
  std::memcpy(&s, &bits, sizeof(s));
  return s;
}

template <int Width>
inline float QuantisedBoxLanes<Width>::lo_plane(int axis, int lane) const {
  return std::fma(float(lo[axis][lane]), scale(axis), origin[axis]);
}

template <int Width>
inline float QuantisedBoxLanes<Width>::hi_plane(int axis, int lane) const {
  return std::fma(float(hi[axis][lane]), scale(axis), origin[axis]);
}

template <int Width>
inline Aabb QuantisedBoxLanes<Width>::lane_box(int lane) const {
  if ((used >> lane & 1u) == 0) return {};
  Aabb box;
  for (int axis = 0; axis < 3; ++axis) {
    box.lo[axis] = lo_plane(axis, lane);
    box.hi[axis] = hi_plane(axis, lane);
  }
  return box;
}

template <int Width>
inline BoxLanes<Width> QuantisedBoxLanes<Width>::dequantised() const {
  using L = FloatLanes<Width>;
  using B = ByteLanes<Width>;
  BoxLanes<Width> out;
  for (int axis = 0; axis < 3; ++axis) {
    const typename L::type s = L::broadcast(scale(axis));
    const typename L::type o = L::broadcast(origin[axis]);
    L::store(out.lo[axis], B::fmadd(B::load(lo[axis]), s, o));
    L::store(out.hi[axis], B::fmadd(B::load(hi[axis]), s, o));
  }
  for (int lane = 0; lane < Width; ++lane)
    if ((used >> lane & 1u) == 0) out.set(lane, Aabb{});
  return out;
}

// intersect_box_lanes() (box_lanes.h) on the dequantised lanes: the planes by
// the fma above, then the same slab test with the same operations. Bit i is
// set when lane i holds a box entered within [t_min, t_max]; t_entry[i] is
// its entry then.
template <int Width>
[[gnu::always_inline]] inline uint32_t intersect_box_lanes(const QuantisedBoxLanes<Width>& boxes,
                                                           const RayBoxLanes<Width>& ray,
                                                           float t_min, float t_max,
                                                           float (&t_entry)[Width]) {
  using L = FloatLanes<Width>;
  using B = ByteLanes<Width>;
  typename L::type lo = L::broadcast(t_min);
  typename L::type hi = L::broadcast(t_max);
  for (int axis = 0; axis < 3; ++axis) {
    const typename L::type s = L::broadcast(boxes.scale(axis));
    const typename L::type o = L::broadcast(boxes.origin[axis]);
    // The near plane by the sign of the direction, as intersect_box() picks it.
    const bool negative = ray.scalar.negative[axis];
    const typename L::type near_plane =
        B::fmadd(B::load(negative ? boxes.hi[axis] : boxes.lo[axis]), s, o);
    const typename L::type far_plane =
        B::fmadd(B::load(negative ? boxes.lo[axis] : boxes.hi[axis]), s, o);
    const typename L::type t_near =
        L::mul(L::sub(near_plane, ray.origin[axis]), ray.inv_direction[axis]);
    const typename L::type t_far =
        L::mul(L::sub(far_plane, ray.origin[axis]), ray.inv_direction[axis]);
    lo = L::max(t_near, lo);
    hi = L::min(t_far, hi);
  }
  L::store(t_entry, lo);
  return L::less_equal(lo, hi) & boxes.used;
}

}  // namespace tracer
