#pragma once
// intersect_triangle() for up to 8 triangles at once (AVX2). Each lane does
// the scalar test's floating-point operations in the scalar test's order (the
// cross and dot products as glm writes them, no FMA), so a lane's t, u and v
// are bit for bit what intersect_triangle() computes for that triangle.
#include <cstdint>

#include "tracer/geometry/avx2.h"
#include "tracer/geometry/ray.h"
#include "tracer/geometry/triangle_intersect.h"

namespace tracer {

// The stored results of one 8-lane test (intersect_lanes below, which
// returns the mask of the lanes that hit).
struct TriangleHits8 {
  alignas(32) float t[8];
  alignas(32) float u[8];
  alignas(32) float v[8];
};

// Eight triangles' v0, e1 and e2 in registers, one lane per triangle: loaded
// straight from structure-of-arrays storage (leaf_triangles.h), or one
// triangle broadcast into every lane for a packet of rays.
struct TriangleLanes8 {
  __m256 v0[3];  // [axis]
  __m256 e1[3];
  __m256 e2[3];
};

// Eight rays in registers, one lane per ray: a packet of rays against one
// triangle (broadcast into every lane of TriangleLanes8), or one ray
// broadcast against eight triangles.
struct RayLanes8 {
  __m256 origin[3];  // [axis]
  __m256 direction[3];
  __m256 t_min;
};

inline RayLanes8 broadcast_ray(const Ray& ray) {
  RayLanes8 lanes;
  for (int axis = 0; axis < 3; ++axis) {
    lanes.origin[axis] = _mm256_set1_ps(ray.origin[axis]);
    lanes.direction[axis] = _mm256_set1_ps(ray.direction[axis]);
  }
  lanes.t_min = _mm256_set1_ps(ray.t_min);
  return lanes;
}

// The results of one 8-lane test, still in registers: hit is all ones in the
// lanes that hit with t > t_min.
struct LaneHits8 {
  __m256 t, u, v;
  __m256 hit;
};

// The arithmetic of intersect_triangle(), 8 (ray, triangle) pairs at once,
// lane i testing ray lane i against triangle lane i. kEarlyOut returns as
// soon as every lane has failed the u test (t, u and v are then not filled
// in): it pays for a packet of coherent rays against one triangle, which all
// miss it together most of the time, not for one ray against 8 triangles
// (1% more instructions there, by callgrind).
template <bool kEarlyOut = false>
inline LaneHits8 intersect_lanes(const RayLanes8& ray, const TriangleLanes8& tri) {
  const __m256 v0x = tri.v0[0], v0y = tri.v0[1], v0z = tri.v0[2];
  const __m256 e1x = tri.e1[0], e1y = tri.e1[1], e1z = tri.e1[2];
  const __m256 e2x = tri.e2[0], e2y = tri.e2[1], e2z = tri.e2[2];
  const __m256 dx = ray.direction[0];
  const __m256 dy = ray.direction[1];
  const __m256 dz = ray.direction[2];
  const auto mul = [](__m256 a, __m256 b) { return _mm256_mul_ps(a, b); };
  const auto sub = [](__m256 a, __m256 b) { return _mm256_sub_ps(a, b); };
  const auto add = [](__m256 a, __m256 b) { return _mm256_add_ps(a, b); };
  // glm::cross(a, b) = (a.y*b.z - b.y*a.z, a.z*b.x - b.z*a.x, a.x*b.y - b.x*a.y)
  // glm::dot(a, b)   = (a.x*b.x + a.y*b.y) + a.z*b.z
  const __m256 px = sub(mul(dy, e2z), mul(e2y, dz));
  const __m256 py = sub(mul(dz, e2x), mul(e2z, dx));
  const __m256 pz = sub(mul(dx, e2y), mul(e2x, dy));
  const __m256 det = add(add(mul(e1x, px), mul(e1y, py)), mul(e1z, pz));
  const __m256 sign_bit = _mm256_set1_ps(-0.0f);
  __m256 ok = _mm256_cmp_ps(_mm256_andnot_ps(sign_bit, det), _mm256_setzero_ps(), _CMP_GT_OQ);
  const __m256 inv_det = _mm256_div_ps(_mm256_set1_ps(1.0f), det);
  const __m256 sx = sub(ray.origin[0], v0x);
  const __m256 sy = sub(ray.origin[1], v0y);
  const __m256 sz = sub(ray.origin[2], v0z);
  const __m256 u = mul(add(add(mul(sx, px), mul(sy, py)), mul(sz, pz)), inv_det);
  const __m256 zero = _mm256_setzero_ps();
  const __m256 one = _mm256_set1_ps(1.0f);
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(u, zero, _CMP_GE_OQ));
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(u, one, _CMP_LE_OQ));
  if constexpr (kEarlyOut)
    if (_mm256_testz_ps(ok, ok)) return {u, u, u, ok};
  const __m256 qx = sub(mul(sy, e1z), mul(e1y, sz));
  const __m256 qy = sub(mul(sz, e1x), mul(e1z, sx));
  const __m256 qz = sub(mul(sx, e1y), mul(e1x, sy));
  const __m256 v = mul(add(add(mul(dx, qx), mul(dy, qy)), mul(dz, qz)), inv_det);
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(v, zero, _CMP_GE_OQ));
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(add(u, v), one, _CMP_LE_OQ));
  const __m256 t = mul(add(add(mul(e2x, qx), mul(e2y, qy)), mul(e2z, qz)), inv_det);
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(t, ray.t_min, _CMP_GT_OQ));
  // isfinite(t): |t| < inf, false for NaN too.
  ok = _mm256_and_ps(
      ok, _mm256_cmp_ps(_mm256_andnot_ps(sign_bit, t), _mm256_set1_ps(kInfinity), _CMP_LT_OQ));
  return {t, u, v, ok};
}

// The same, stored: returns the mask of lanes that hit with t > t_min and
// writes t, u and v for every lane.
inline uint32_t intersect_lanes(const RayLanes8& ray, const TriangleLanes8& tri,
                                TriangleHits8& out) {
  const LaneHits8 hits = intersect_lanes(ray, tri);
  _mm256_store_ps(out.t, hits.t);
  _mm256_store_ps(out.u, hits.u);
  _mm256_store_ps(out.v, hits.v);
  return uint32_t(_mm256_movemask_ps(hits.hit));
}

// One ray against eight triangles.
inline uint32_t intersect_lanes(const Ray& ray, const TriangleLanes8& tri, TriangleHits8& out) {
  return intersect_lanes(broadcast_ray(ray), tri, out);
}

}  // namespace tracer
