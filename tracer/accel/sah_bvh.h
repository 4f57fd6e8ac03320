#pragma once
// A binary BVH built with binned SAH (binned_sah_builder.h): 32-byte nodes,
// the two children of a node side by side, depth-first layout. Closest-hit
// traversal visits the nearer child first and skips any box that starts
// beyond the best hit so far; occlusion has its own any-hit loop that stops at
// the first hit and visits the farther child first (see occluded()). Each
// triangle is stored once, in leaf order (leaf_triangles.h), so a leaf of up
// to 8 triangles is one 8-wide test on consecutive lanes.
#include <cstdint>
#include <vector>

#include "tracer/accel/accel.h"
#include "tracer/accel/binned_sah_builder.h"
#include "tracer/accel/bvh_node.h"
#include "tracer/accel/intersector.h"
#include "tracer/accel/leaf_test.h"
#include "tracer/accel/leaf_triangles.h"
#include "tracer/scene/scene.h"

namespace tracer {

class SahBvh final : public Accel {
 public:
  SahBvh(const Scene& scene, const BinnedSahBuilder::Config& config,
         Intersector intersector = Intersector::moller_trumbore);
  Hit closest_hit(const Ray& ray, TraversalCounters& counters) const override;
  bool occluded(const Ray& ray, TraversalCounters& counters) const override;
  AccelStats stats() const override;
  TreeBoxes tree_boxes() const override;
  Hit closest_hit_visiting(const Ray& ray, TraversalCounters& counters,
                           VisitedBoxes& visited) const override;
  bool occluded_visiting(const Ray& ray, TraversalCounters& counters,
                         VisitedBoxes& visited) const override;

  const BinaryBvh& tree() const { return tree_; }
  bool same_tree(const SahBvh& other) const { return tree_ == other.tree_; }

 private:
  // The traversals, calling visit(node) for each node they take up: a no-op
  // in closest_hit and occluded, so a frame's code is what it was.
  template <class Visit>
  Hit closest_hit_with(const Ray& ray, TraversalCounters& counters, Visit&& visit) const;
  template <class Visit>
  bool occluded_with(const Ray& ray, TraversalCounters& counters, Visit&& visit) const;
  // A node's index in tree_boxes(): the root 0, then pair p's children 2p - 1 and 2p.
  uint32_t box_index(const BvhNode* node) const;

  BinaryBvh tree_;
  LeafTest<LeafTriangles> leaf_test_;  // leaf ranges index the tree's triangle order
  int depth_limit_ = 0;
};

}  // namespace tracer
