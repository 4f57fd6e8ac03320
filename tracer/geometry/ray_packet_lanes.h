#pragma once
// A RayPacket's rays in AVX2 registers, one ray per lane, for the packet
// kernels. A Ray is 8 floats, so the packet is an 8x8 matrix: 8 row loads
// and a transpose, where filling the lanes one float at a time costs a
// store-forwarding stall per vector (a fifth of a packet's time, measured).
#include <cstddef>
#include <cstdint>

#include "tracer/geometry/ray_packet.h"
#include "tracer/geometry/triangle_intersect8.h"

#if defined(__AVX2__)
#include <immintrin.h>

namespace tracer {

struct PacketLanes8 {
  RayLanes8 rays;           // origin, direction, t_min
  __m256 inv_direction[3];  // 1 / direction, correctly rounded as in RayBoxQuery
  uint32_t valid = 0;       // bit per ray in use
};

inline PacketLanes8 load_packet_lanes(const RayPacket& packet) {
  static_assert(sizeof(Ray) == 8 * sizeof(float), "a Ray is one row of 8 floats");
  static_assert(
      offsetof(Ray, direction) == 3 * sizeof(float) && offsetof(Ray, t_min) == 6 * sizeof(float),
      "the transpose below names the Ray's columns");
  const int n = packet.count < RayPacket::kSize ? packet.count : RayPacket::kSize;
  __m256 row[8];
  for (int lane = 0; lane < 8; ++lane)  // spare lanes repeat ray 0; they are masked off
    row[lane] = _mm256_loadu_ps(&packet.rays[lane < n ? lane : 0].origin.x);
  // 8x8 transpose: unpack pairs, shuffle quads, swap 128-bit halves.
  __m256 pair[8], quad[8];
  for (int i = 0; i < 4; ++i) {
    pair[2 * i] = _mm256_unpacklo_ps(row[2 * i], row[2 * i + 1]);
    pair[2 * i + 1] = _mm256_unpackhi_ps(row[2 * i], row[2 * i + 1]);
  }
  for (int half = 0; half < 2; ++half) {
    const int p = 4 * half;
    quad[p + 0] = _mm256_shuffle_ps(pair[p + 0], pair[p + 2], 0x44);
    quad[p + 1] = _mm256_shuffle_ps(pair[p + 0], pair[p + 2], 0xEE);
    quad[p + 2] = _mm256_shuffle_ps(pair[p + 1], pair[p + 3], 0x44);
    quad[p + 3] = _mm256_shuffle_ps(pair[p + 1], pair[p + 3], 0xEE);
  }
  __m256 column[8];
  for (int i = 0; i < 4; ++i) {
    column[i] = _mm256_permute2f128_ps(quad[i], quad[i + 4], 0x20);
    column[i + 4] = _mm256_permute2f128_ps(quad[i], quad[i + 4], 0x31);
  }
  PacketLanes8 lanes;
  const __m256 one = _mm256_set1_ps(1.0f);
  for (int axis = 0; axis < 3; ++axis) {
    lanes.rays.origin[axis] = column[axis];
    lanes.rays.direction[axis] = column[3 + axis];
    lanes.inv_direction[axis] = _mm256_div_ps(one, column[3 + axis]);
  }
  lanes.rays.t_min = column[6];
  lanes.valid = n <= 0 ? 0u : n >= 8 ? 0xffu : (1u << n) - 1u;
  return lanes;
}

// Bit masks and lane masks: lane i all ones where bit i is set.
inline __m256 lane_mask(uint32_t bits) {
  const __m256i lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256i selected = _mm256_and_si256(_mm256_set1_epi32(int(bits)), lane_bit);
  return _mm256_castsi256_ps(_mm256_cmpeq_epi32(selected, lane_bit));
}

}  // namespace tracer
#endif
