#pragma once
// Triangles in a tree's leaf order, as v0, e1, e2 in structure of arrays, so a
// leaf of up to 8 consecutive triangles is one 8-wide test
// (triangle_intersect8.h) on consecutive lanes. The trees' layout for the leaf
// test (leaf_test.h): the binary SAH BVH and the wide BVH collapsed from it
// keep the builder's triangle order, the octree its leaves' lists one after
// the other.
#include <cstdint>
#include <vector>

#include "tracer/accel/build_mode.h"
#include "tracer/base/huge_page_vector.h"
#include "tracer/geometry/ray.h"
#include "tracer/geometry/ray_packet.h"
#include "tracer/geometry/ray_packet_lanes.h"
#include "tracer/geometry/triangle_intersect8.h"
#include "tracer/scene/scene.h"

namespace tracer {

class LeafTriangles {
 public:
  LeafTriangles() = default;
  // order: triangle ids, leaf by leaf. A parallel build fills the rows on two
  // threads; every slot is written once, from the same triangle, either way.
  LeafTriangles(const Scene& scene, std::vector<uint32_t> order, BuildMode build);

  size_t size() const { return order_.size(); }
  const std::vector<uint32_t>& order() const { return order_; }
  uint32_t id(uint32_t i) const { return order_[i]; }
  size_t bytes() const { return rows_.size() * sizeof(float) + order_.size() * sizeof(uint32_t); }

  // The closest hit among leaf triangles [first, first + count), by is_closer,
  // 8 at a time (Moller-Trumbore, triangle_intersect8.h).
  inline void closest_in_range(const Ray& ray, uint32_t first, uint32_t count, Hit& best) const;
  // The first of them (in leaf order) hit before ray.t_max; first + count if none is.
  inline uint32_t first_occluder_in_range(const Ray& ray, uint32_t first, uint32_t count) const;
  // The rays of `active` (bit per lane of `rays`, from `packet`) against the
  // same triangles, each ray's closest hit kept in its lane of `best`, bit
  // for bit as if each ray were alone: the wide BVH's packet kernel.
  inline void closest_in_range(const RayPacket& packet, const RayLanes8& rays, uint32_t active,
                               uint32_t first, uint32_t count, PacketHits& best) const;
  // The rays of `active` that some of the same triangles occlude (hit with
  // t_min < t < t_max, each ray's own t_max in its lane), as a bit mask: bit
  // for bit each ray's first_occluder_in_range() < first + count.
  inline uint32_t occluded_in_range(const RayPacket& packet, const RayLanes8& rays, __m256 t_max,
                                    uint32_t active, uint32_t first, uint32_t count) const;

  // The 9 coordinates of leaf-ordered triangle i: rows_[row * stride_ + i],
  // rows v0.x, v0.y, v0.z, e1.x, ..., e2.z.
  static constexpr int kRows = 9;
  const float* row(int r) const { return rows_.data() + size_t(r) * stride_; }
  size_t stride() const { return stride_; }

 private:
  std::vector<uint32_t> order_;
  // Padded with 7 zero (never hit) triangles past the last one, so an 8-wide
  // load from any leaf's first triangle stays inside its row.
  HugePageVector<float> rows_;
  size_t stride_ = 0;
};

namespace leaf_lanes {
// Lanes first .. first + 7 of the rows, whichever leaf they belong to: the
// caller masks off the lanes past its leaf.
inline TriangleLanes8 load(const LeafTriangles& triangles, uint32_t first) {
  TriangleLanes8 lanes;
  for (int axis = 0; axis < 3; ++axis) {
    lanes.v0[axis] = _mm256_loadu_ps(triangles.row(0 + axis) + first);
    lanes.e1[axis] = _mm256_loadu_ps(triangles.row(3 + axis) + first);
    lanes.e2[axis] = _mm256_loadu_ps(triangles.row(6 + axis) + first);
  }
  return lanes;
}
// Leaf-ordered triangle i in every lane: one triangle against a packet's rays.
inline TriangleLanes8 broadcast(const LeafTriangles& triangles, uint32_t i) {
  TriangleLanes8 lanes;
  for (int axis = 0; axis < 3; ++axis) {
    lanes.v0[axis] = _mm256_broadcast_ss(triangles.row(0 + axis) + i);
    lanes.e1[axis] = _mm256_broadcast_ss(triangles.row(3 + axis) + i);
    lanes.e2[axis] = _mm256_broadcast_ss(triangles.row(6 + axis) + i);
  }
  return lanes;
}
inline uint32_t mask(uint32_t lanes) { return lanes >= 8 ? 0xffu : (1u << lanes) - 1u; }
}  // namespace leaf_lanes

inline void LeafTriangles::closest_in_range(const Ray& ray, uint32_t first, uint32_t count,
                                            Hit& best) const {
  const uint32_t end = first + count;
  for (; first < end; first += 8) {
    TriangleHits8 hits;
    uint32_t mask =
        intersect_lanes(ray, leaf_lanes::load(*this, first), hits) & leaf_lanes::mask(end - first);
    for (; mask != 0; mask &= mask - 1) {
      const int lane = __builtin_ctz(mask);
      const uint32_t id = order_[first + uint32_t(lane)];
      if (is_closer(hits.t[lane], id, best)) best = {hits.t[lane], id, hits.u[lane], hits.v[lane]};
    }
  }
}

inline uint32_t LeafTriangles::first_occluder_in_range(const Ray& ray, uint32_t first,
                                                       uint32_t count) const {
  const uint32_t end = first + count;
  for (; first < end; first += 8) {
    TriangleHits8 hits;
    uint32_t mask =
        intersect_lanes(ray, leaf_lanes::load(*this, first), hits) & leaf_lanes::mask(end - first);
    for (; mask != 0; mask &= mask - 1) {
      const int lane = __builtin_ctz(mask);
      if (hits.t[lane] < ray.t_max) return first + uint32_t(lane);
    }
  }
  return end;
}

inline void LeafTriangles::closest_in_range(const RayPacket& packet, const RayLanes8& rays,
                                            uint32_t active, uint32_t first, uint32_t count,
                                            PacketHits& best) const {
  // Fewer rays than triangles: each ray against the leaf 8 triangles at a
  // time, as a single ray is (the same arithmetic either way).
  if (uint32_t(__builtin_popcount(active)) < count) {
    best.store();
    for (uint32_t mask = active; mask != 0; mask &= mask - 1) {
      const int lane = __builtin_ctz(mask);
      closest_in_range(packet.rays[lane], first, count, best.hits[lane]);
    }
    best.load();
    return;
  }
  // Otherwise each triangle once, broadcast against all the rays.
  const __m256 active_lanes = lane_mask(active);
  for (uint32_t i = first; i < first + count; ++i) {
    const TriangleLanes8 triangle = leaf_lanes::broadcast(*this, i);
    const LaneHits8 h = intersect_lanes</*kEarlyOut=*/true>(rays, triangle);
    const __m256 hit = _mm256_and_ps(h.hit, active_lanes);
    if (!_mm256_testz_ps(hit, hit)) best.keep_closer(h, order_[i], hit);
  }
}

inline uint32_t LeafTriangles::occluded_in_range(const RayPacket& packet, const RayLanes8& rays,
                                                 __m256 t_max, uint32_t active, uint32_t first,
                                                 uint32_t count) const {
  uint32_t occluded = 0;
  // Fewer rays than triangles: each ray alone, 8 triangles at a time.
  if (uint32_t(__builtin_popcount(active)) < count) {
    for (uint32_t mask = active; mask != 0; mask &= mask - 1) {
      const int lane = __builtin_ctz(mask);
      if (first_occluder_in_range(packet.rays[lane], first, count) < first + count)
        occluded |= 1u << lane;
    }
    return occluded;
  }
  // Otherwise each triangle once against the rays not yet occluded.
  for (uint32_t i = first; i < first + count && active != 0; ++i) {
    const TriangleLanes8 triangle = leaf_lanes::broadcast(*this, i);
    const LaneHits8 h = intersect_lanes</*kEarlyOut=*/true>(rays, triangle);
    const __m256 before_end = _mm256_cmp_ps(h.t, t_max, _CMP_LT_OQ);
    const uint32_t hit = active & uint32_t(_mm256_movemask_ps(_mm256_and_ps(h.hit, before_end)));
    occluded |= hit;
    active &= ~hit;
  }
  return occluded;
}

}  // namespace tracer
