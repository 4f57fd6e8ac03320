#pragma once
// Triangles in a BVH's leaf order, as v0, e1, e2 in structure of arrays, so a
// leaf of up to 8 consecutive triangles is one 8-wide test
// (triangle_intersect8.h) on consecutive lanes. Shared by the binary SAH BVH
// and the wide BVH collapsed from it: both keep the builder's triangle order.
#include <cstdint>
#include <vector>

#include "tracer/accel/build_mode.h"
#include "tracer/base/huge_page_vector.h"
#include "tracer/geometry/ray.h"
#include "tracer/geometry/triangle_intersect.h"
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

  // The closest hit among leaf triangles [first, first + count), by is_closer.
  inline void closest_in_range(const Ray& ray, uint32_t first, uint32_t count, Hit& best) const;
  // True when one of them is hit before ray.t_max.
  inline bool any_in_range(const Ray& ray, uint32_t first, uint32_t count) const;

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

#if defined(__AVX2__)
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

inline bool LeafTriangles::any_in_range(const Ray& ray, uint32_t first, uint32_t count) const {
  const uint32_t end = first + count;
  for (; first < end; first += 8) {
    TriangleHits8 hits;
    uint32_t mask =
        intersect_lanes(ray, leaf_lanes::load(*this, first), hits) & leaf_lanes::mask(end - first);
    for (; mask != 0; mask &= mask - 1)
      if (hits.t[__builtin_ctz(mask)] < ray.t_max) return true;
  }
  return false;
}
#else
namespace leaf_lanes {
inline bool test_one(const LeafTriangles& triangles, const Ray& ray, uint32_t i, TriangleHit& hit) {
  const auto vec = [&](int row0) {
    return glm::vec3(triangles.row(row0)[i], triangles.row(row0 + 1)[i],
                     triangles.row(row0 + 2)[i]);
  };
  return intersect_triangle(ray, vec(0), vec(3), vec(6), hit);
}
}  // namespace leaf_lanes

inline void LeafTriangles::closest_in_range(const Ray& ray, uint32_t first, uint32_t count,
                                            Hit& best) const {
  for (uint32_t i = first; i < first + count; ++i) {
    TriangleHit h;
    const uint32_t id = order_[i];
    if (leaf_lanes::test_one(*this, ray, i, h) && is_closer(h.t, id, best))
      best = {h.t, id, h.u, h.v};
  }
}

inline bool LeafTriangles::any_in_range(const Ray& ray, uint32_t first, uint32_t count) const {
  for (uint32_t i = first; i < first + count; ++i) {
    TriangleHit h;
    if (leaf_lanes::test_one(*this, ray, i, h) && h.t < ray.t_max) return true;
  }
  return false;
}
#endif

}  // namespace tracer
