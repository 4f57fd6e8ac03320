#pragma once
// Eight glm::vec3 in lanes (one register of 8 floats per coordinate) and the
// few glm operations the shader's packet path uses, each with glm's own float
// operations in glm's order: dot(a, b) is (a.x*b.x + a.y*b.y) + a.z*b.z as
// glm's compute_dot, a vector over a scalar is a division per coordinate. The
// build has -ffp-contract=off, so nothing is fused, and lane i of a result is
// the glm expression on lane i's values bit for bit.
#include <cstring>
#include <glm/vec3.hpp>

#include "tracer/geometry/avx2.h"

namespace tracer {

struct Vec3Lanes {
  __m256 x, y, z;

  static Vec3Lanes broadcast(const glm::vec3& v) {
    return {_mm256_set1_ps(v.x), _mm256_set1_ps(v.y), _mm256_set1_ps(v.z)};
  }
  // Lane i from v[i].
  static Vec3Lanes from(const glm::vec3 (&v)[8]) {
    return {_mm256_setr_ps(v[0].x, v[1].x, v[2].x, v[3].x, v[4].x, v[5].x, v[6].x, v[7].x),
            _mm256_setr_ps(v[0].y, v[1].y, v[2].y, v[3].y, v[4].y, v[5].y, v[6].y, v[7].y),
            _mm256_setr_ps(v[0].z, v[1].z, v[2].z, v[3].z, v[4].z, v[5].z, v[6].z, v[7].z)};
  }
  // Lane i from *v[i]: each vector's three floats in two loads (x and y as
  // one 8-byte load, z inserted), then the 8 rows transposed into the lanes.
  static Vec3Lanes gather(const glm::vec3* const (&v)[8]) {
    __m128 row[8];
    for (int i = 0; i < 8; ++i) {
      double xy;
      std::memcpy(&xy, &v[i]->x, sizeof xy);
      row[i] = _mm_insert_ps(_mm_castpd_ps(_mm_set_sd(xy)), _mm_set_ss(v[i]->z), 0x20);
    }
    // Lanes 0-3 from rows 0-3 in the low half, 4-7 in the high half.
    __m256 quad[4];
    for (int i = 0; i < 4; ++i)
      quad[i] = _mm256_insertf128_ps(_mm256_castps128_ps256(row[i]), row[i + 4], 1);
    const __m256 xy01 = _mm256_unpacklo_ps(quad[0], quad[1]);  // x0 x1 y0 y1
    const __m256 z01 = _mm256_unpackhi_ps(quad[0], quad[1]);   // z0 z1 0 0
    const __m256 xy23 = _mm256_unpacklo_ps(quad[2], quad[3]);
    const __m256 z23 = _mm256_unpackhi_ps(quad[2], quad[3]);
    return {_mm256_shuffle_ps(xy01, xy23, 0x44), _mm256_shuffle_ps(xy01, xy23, 0xEE),
            _mm256_shuffle_ps(z01, z23, 0x44)};
  }
  void store(glm::vec3 (&out)[8]) const {
    alignas(32) float xs[8], ys[8], zs[8];
    _mm256_store_ps(xs, x);
    _mm256_store_ps(ys, y);
    _mm256_store_ps(zs, z);
    for (int i = 0; i < 8; ++i) out[i] = glm::vec3(xs[i], ys[i], zs[i]);
  }
};

inline Vec3Lanes operator+(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {_mm256_add_ps(a.x, b.x), _mm256_add_ps(a.y, b.y), _mm256_add_ps(a.z, b.z)};
}
inline Vec3Lanes operator-(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {_mm256_sub_ps(a.x, b.x), _mm256_sub_ps(a.y, b.y), _mm256_sub_ps(a.z, b.z)};
}
inline Vec3Lanes operator*(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {_mm256_mul_ps(a.x, b.x), _mm256_mul_ps(a.y, b.y), _mm256_mul_ps(a.z, b.z)};
}
// glm's scalar * vec3 and vec3 * scalar: one product per coordinate.
inline Vec3Lanes operator*(__m256 s, const Vec3Lanes& a) {
  return {_mm256_mul_ps(s, a.x), _mm256_mul_ps(s, a.y), _mm256_mul_ps(s, a.z)};
}
inline Vec3Lanes operator/(const Vec3Lanes& a, __m256 s) {
  return {_mm256_div_ps(a.x, s), _mm256_div_ps(a.y, s), _mm256_div_ps(a.z, s)};
}
// Negation flips the sign bits, as the scalar unary minus does.
inline Vec3Lanes operator-(const Vec3Lanes& a) {
  const __m256 sign = _mm256_set1_ps(-0.0f);
  return {_mm256_xor_ps(a.x, sign), _mm256_xor_ps(a.y, sign), _mm256_xor_ps(a.z, sign)};
}

inline __m256 dot(const Vec3Lanes& a, const Vec3Lanes& b) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a.x, b.x), _mm256_mul_ps(a.y, b.y)),
                       _mm256_mul_ps(a.z, b.z));
}
// glm::cross, its products and differences in glm's order.
inline Vec3Lanes cross(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {_mm256_sub_ps(_mm256_mul_ps(a.y, b.z), _mm256_mul_ps(b.y, a.z)),
          _mm256_sub_ps(_mm256_mul_ps(a.z, b.x), _mm256_mul_ps(b.z, a.x)),
          _mm256_sub_ps(_mm256_mul_ps(a.x, b.y), _mm256_mul_ps(b.x, a.y))};
}
// Lane by lane: b where `take` is all ones, a elsewhere.
inline Vec3Lanes select(const Vec3Lanes& a, const Vec3Lanes& b, __m256 take) {
  return {_mm256_blendv_ps(a.x, b.x, take), _mm256_blendv_ps(a.y, b.y, take),
          _mm256_blendv_ps(a.z, b.z, take)};
}
// All ones in the lanes where every coordinate is finite (std::isfinite).
inline __m256 finite_lanes(const Vec3Lanes& a) {
  const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const __m256 largest = _mm256_set1_ps(3.40282347e38f);
  const auto finite = [&](__m256 v) {
    return _mm256_cmp_ps(_mm256_and_ps(v, abs_mask), largest, _CMP_LE_OQ);
  };
  return _mm256_and_ps(_mm256_and_ps(finite(a.x), finite(a.y)), finite(a.z));
}

}  // namespace tracer
