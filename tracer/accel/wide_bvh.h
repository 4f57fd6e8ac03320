#pragma once
// A wide BVH: the binned SAH binary tree (binned_sah_builder.h) collapsed into
// nodes of Width children (wide_bvh_collapse.h), traced one ray at a time with
// all of a node's child boxes tested in one SIMD pass (Wald, Benthin & Boulos,
// "Getting Rid of Packets", 2008; Afra et al., "Embree's 8-wide BVH"/"Faster
// incoherent ray traversal using 8-wide AVX instructions", 2013). The hit
// children are visited nearest first (a sort of at most Width entry
// distances), and a popped entry that starts beyond the best hit is skipped.
// Leaves are the binary leaves: up to 8 consecutive triangles, one 8-wide
// Moller-Trumbore pass (leaf_test.h, leaf_triangles.h), so the hits are the
// scalar test's bit for bit. occluded() has its own any-hit loop, with no sort.
//
// Width 8 is the one the stage table uses: on this machine (AVX2 Zen, 2
// cores) it traced CornellBox-Water's Whitted frame faster than width 4
// (README, "wide: 4 or 8"). The child boxes are floats: quantised ones
// (a byte a plane, 128-byte nodes, 45 instead of 50 bytes a triangle) cost
// the single-ray loops 18-22% more instructions and measured slower
// (wide_bvh_collapse.h; docs/design/wide-and-packets.md, 2026-12-16).
#include <cstdint>
#include <utility>
#include <vector>

#include "tracer/accel/accel.h"
#include "tracer/accel/binned_sah_builder.h"
#include "tracer/accel/intersector.h"
#include "tracer/accel/leaf_test.h"
#include "tracer/accel/leaf_triangles.h"
#include "tracer/accel/wide_bvh_collapse.h"
#include "tracer/scene/scene.h"

namespace tracer {

inline constexpr int kWideBvhWidth = 8;

template <int Width>
class WideBvh final : public Accel {
 public:
  WideBvh(const Scene& scene, const BinnedSahBuilder::Config& config,
          Intersector intersector = Intersector::moller_trumbore);
  Hit closest_hit(const Ray& ray, TraversalCounters& counters) const override;
  bool occluded(const Ray& ray, TraversalCounters& counters) const override;
  AccelStats stats() const override;
  // Width 8 with Moller-Trumbore: a packet kernel (rays in lanes,
  // see closest_hit_packet in wide_bvh.cpp); otherwise the rays one by one.
  void closest_hit_packet(const RayPacket& packet, Hit* hits,
                          TraversalCounters& counters) const override;
  bool traces_packets() const override;
  // Width 8 with Moller-Trumbore: an any-hit packet kernel for shadow rays.
  uint32_t occluded_packet(const RayPacket& packet, TraversalCounters& counters) const override;
  bool traces_shadow_packets() const override;
  // The root (the union of its children) is box 0; every child lane of every
  // node is a box, parents before children.
  TreeBoxes tree_boxes() const override;
  Hit closest_hit_visiting(const Ray& ray, TraversalCounters& counters,
                           VisitedBoxes& visited) const override;
  bool occluded_visiting(const Ray& ray, TraversalCounters& counters,
                         VisitedBoxes& visited) const override;

  const WideTree<Width>& tree() const { return tree_; }
  const LeafTriangles& triangles() const { return leaf_test_.triangles(); }
  bool same_tree(const WideBvh& other) const {
    return tree_ == other.tree_ && triangles().order() == other.triangles().order();
  }

 private:
  // The traversals, calling visit(child, count) for each entry they take up
  // (a node: its index and count 0; a leaf: its first triangle and count): a
  // no-op in closest_hit and occluded, so a frame's code is what it was.
  template <class Visit>
  Hit closest_hit_with(const Ray& ray, TraversalCounters& counters, Visit&& visit) const;
  template <class Visit>
  bool occluded_with(const Ray& ray, TraversalCounters& counters, Visit&& visit) const;
  // Those entries as indices into tree_boxes().
  VisitedBoxes box_indices(const std::vector<std::pair<uint32_t, uint32_t>>& entries) const;

  WideTree<Width> tree_;
  LeafTest<LeafTriangles> leaf_test_;  // leaf ranges index the binary tree's triangle order
  int depth_limit_ = 0;
};

extern template class WideBvh<4>;
extern template class WideBvh<8>;

}  // namespace tracer
