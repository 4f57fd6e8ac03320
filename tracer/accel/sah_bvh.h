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

  const BinaryBvh& tree() const { return tree_; }
  bool same_tree(const SahBvh& other) const { return tree_ == other.tree_; }

 private:
  BinaryBvh tree_;
  LeafTest<LeafTriangles> leaf_test_;  // leaf ranges index the tree's triangle order
  int depth_limit_ = 0;
};

}  // namespace tracer
