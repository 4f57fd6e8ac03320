#pragma once
// A RayPacket's rays in AVX2 registers, one ray per lane, for the packet
// kernels, and their best hits (PacketHits). A Ray is 8 floats, so the packet
// is an 8x8 matrix: 8 row loads and a transpose, where filling the lanes one
// float at a time costs a store-forwarding stall per vector (a fifth of a
// packet's time, measured).
#include <cstddef>
#include <cstdint>

#include "tracer/geometry/avx2.h"
#include "tracer/geometry/ray.h"
#include "tracer/geometry/ray_packet.h"
#include "tracer/geometry/triangle_intersect8.h"

namespace tracer {

struct PacketLanes8 {
  RayLanes8 rays;           // origin, direction, t_min
  __m256 t_max;             // for occlusion: the far end of each shadow ray
  __m256 inv_direction[3];  // 1 / direction, correctly rounded as in RayBoxQuery
  uint32_t valid = 0;       // bit per ray in use
};

// A Ray is one row of 8 floats, its columns origin, direction, t_min, t_max:
// what the transposes below read and write.
static_assert(sizeof(Ray) == 8 * sizeof(float), "a Ray is one row of 8 floats");
static_assert(offsetof(Ray, direction) == 3 * sizeof(float) &&
                  offsetof(Ray, t_min) == 6 * sizeof(float) &&
                  offsetof(Ray, t_max) == 7 * sizeof(float),
              "the transposes name the Ray's columns");

// An 8x8 matrix of floats transposed in registers: unpack pairs, shuffle
// quads, swap 128-bit halves. Rays (rows of 8 floats) to lanes and back.
inline void transpose8x8(const __m256 (&in)[8], __m256 (&out)[8]) {
  __m256 pair[8], quad[8];
  for (int i = 0; i < 4; ++i) {
    pair[2 * i] = _mm256_unpacklo_ps(in[2 * i], in[2 * i + 1]);
    pair[2 * i + 1] = _mm256_unpackhi_ps(in[2 * i], in[2 * i + 1]);
  }
  for (int half = 0; half < 2; ++half) {
    const int p = 4 * half;
    quad[p + 0] = _mm256_shuffle_ps(pair[p + 0], pair[p + 2], 0x44);
    quad[p + 1] = _mm256_shuffle_ps(pair[p + 0], pair[p + 2], 0xEE);
    quad[p + 2] = _mm256_shuffle_ps(pair[p + 1], pair[p + 3], 0x44);
    quad[p + 3] = _mm256_shuffle_ps(pair[p + 1], pair[p + 3], 0xEE);
  }
  for (int i = 0; i < 4; ++i) {
    out[i] = _mm256_permute2f128_ps(quad[i], quad[i + 4], 0x20);
    out[i + 4] = _mm256_permute2f128_ps(quad[i], quad[i + 4], 0x31);
  }
}

// Appends to `packet` the rays in the lanes of `lanes` (bit per lane, in lane
// order), each written as one 32-byte row: origin, direction, t_min, t_max in
// columns[0..7]. One row store per ray, where a Ray filled float by float
// would stall the row load of load_packet_lanes() (store forwarding).
inline void append_packet_rays(const __m256 (&columns)[8], uint32_t lanes, RayPacket& packet) {
  __m256 row[8];
  transpose8x8(columns, row);
  for (; lanes != 0; lanes &= lanes - 1)
    _mm256_storeu_ps(&packet.rays[packet.count++].origin.x, row[__builtin_ctz(lanes)]);
}

inline PacketLanes8 load_packet_lanes(const RayPacket& packet) {
  const int n = packet.count < RayPacket::kSize ? packet.count : RayPacket::kSize;
  __m256 row[8];
  for (int lane = 0; lane < 8; ++lane)  // spare lanes repeat ray 0; they are masked off
    row[lane] = _mm256_loadu_ps(&packet.rays[lane < n ? lane : 0].origin.x);
  __m256 column[8];
  transpose8x8(row, column);
  PacketLanes8 lanes;
  const __m256 one = _mm256_set1_ps(1.0f);
  for (int axis = 0; axis < 3; ++axis) {
    lanes.rays.origin[axis] = column[axis];
    lanes.rays.direction[axis] = column[3 + axis];
    lanes.inv_direction[axis] = _mm256_div_ps(one, column[3 + axis]);
  }
  lanes.rays.t_min = column[6];
  lanes.t_max = column[7];
  lanes.valid = n <= 0 ? 0u : n >= 8 ? 0xffu : (1u << n) - 1u;
  return lanes;
}

// Bit masks and lane masks: lane i all ones where bit i is set.
inline __m256 lane_mask(uint32_t bits) {
  const __m256i lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256i selected = _mm256_and_si256(_mm256_set1_epi32(int(bits)), lane_bit);
  return _mm256_castsi256_ps(_mm256_cmpeq_epi32(selected, lane_bit));
}

// The 8 rays' best hits, one lane per ray (Hit's fields in columns), updated
// by blends. store() writes them to the caller's Hit array, once when the
// packet's traversal ends, or before work done there one ray at a time, which
// load() then takes back.
struct PacketHits {
  Hit* hits;  // the caller's: one per ray in use
  int count;  // rays in use
  __m256 t = _mm256_set1_ps(kInfinity);
  __m256i triangle = _mm256_set1_epi32(-1);  // kNoTriangle
  __m256 u = _mm256_setzero_ps();
  __m256 v = _mm256_setzero_ps();

  PacketHits(Hit* out, int rays) : hits(out), count(rays) {}

  // is_closer(), lane by lane, for one triangle's hits in the lanes of `hit`.
  void keep_closer(const LaneHits8& h, uint32_t id, __m256 hit) {
    const __m256i ids = _mm256_set1_epi32(int(id));
    // Unsigned id < triangle, as signed after flipping the sign bits.
    const __m256i flip = _mm256_set1_epi32(int(0x80000000u));
    const __m256 lower_id = _mm256_castsi256_ps(
        _mm256_cmpgt_epi32(_mm256_xor_si256(triangle, flip), _mm256_xor_si256(ids, flip)));
    const __m256 closer = _mm256_or_ps(_mm256_cmp_ps(h.t, t, _CMP_LT_OQ),
                                       _mm256_and_ps(_mm256_cmp_ps(h.t, t, _CMP_EQ_OQ), lower_id));
    const __m256 take = _mm256_and_ps(hit, closer);
    t = _mm256_blendv_ps(t, h.t, take);
    u = _mm256_blendv_ps(u, h.u, take);
    v = _mm256_blendv_ps(v, h.v, take);
    triangle = _mm256_castps_si256(
        _mm256_blendv_ps(_mm256_castsi256_ps(triangle), _mm256_castsi256_ps(ids), take));
  }
  void store() const {
    alignas(32) float ts[8], us[8], vs[8];
    alignas(32) uint32_t ids[8];
    _mm256_store_ps(ts, t);
    _mm256_store_ps(us, u);
    _mm256_store_ps(vs, v);
    _mm256_store_si256(reinterpret_cast<__m256i*>(ids), triangle);
    for (int i = 0; i < count; ++i) hits[i] = {ts[i], ids[i], us[i], vs[i]};
  }
  void load() {
    alignas(32) float ts[8], us[8], vs[8];
    alignas(32) uint32_t ids[8];
    _mm256_store_ps(ts, t);  // the spare lanes keep their values
    _mm256_store_ps(us, u);
    _mm256_store_ps(vs, v);
    _mm256_store_si256(reinterpret_cast<__m256i*>(ids), triangle);
    for (int i = 0; i < count; ++i) {
      ts[i] = hits[i].t;
      ids[i] = hits[i].triangle;
      us[i] = hits[i].u;
      vs[i] = hits[i].v;
    }
    t = _mm256_load_ps(ts);
    u = _mm256_load_ps(us);
    v = _mm256_load_ps(vs);
    triangle = _mm256_load_si256(reinterpret_cast<const __m256i*>(ids));
  }
};

}  // namespace tracer
