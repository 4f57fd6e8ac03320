#pragma once
// A binary BVH built with binned SAH (binned_sah_builder.h): 32-byte nodes,
// the two children of a node side by side, depth-first layout. Closest-hit
// traversal visits the nearer child first and skips any box that starts
// beyond the best hit so far; occlusion has its own any-hit loop that stops at
// the first hit and visits the farther child first (see occluded()). Each triangle is stored once, in leaf order, as v0, e1, e2 in
// structure of arrays, so a leaf of up to 8 triangles is one 8-wide test
// (triangle_intersect8.h) on consecutive lanes.
#include <cstdint>
#include <vector>

#include "tracer/accelerator.h"
#include "tracer/binned_sah_builder.h"
#include "tracer/bvh_node.h"
#include "tracer/scene.h"

namespace tracer {

class SahBvh final : public Accelerator {
 public:
  SahBvh(const Scene& scene, const BinnedSahBuilder::Config& config);
  Hit closest_hit(const Ray& ray, TraversalCounters& counters) const override;
  bool occluded(const Ray& ray, TraversalCounters& counters) const override;
  AccelerationStats stats() const override;

  const BinaryBvh& tree() const { return tree_; }
  bool same_tree(const SahBvh& other) const { return tree_ == other.tree_; }

 private:
  // The 9 coordinates of leaf-ordered triangle i: rows_[row * stride_ + i],
  // rows v0.x, v0.y, v0.z, e1.x, ..., e2.z.
  static constexpr int kRows = 9;
  const float* row(int r) const { return rows_.data() + size_t(r) * stride_; }
  void closest_in_leaf(const Ray& ray, const BvhNode& leaf, Hit& best) const;
  bool any_in_leaf(const Ray& ray, const BvhNode& leaf) const;

  BinaryBvh tree_;
  // Padded with 7 zero (never hit) triangles past the last one, so an 8-wide
  // load from any leaf's first triangle stays inside its row.
  std::vector<float> rows_;
  size_t stride_ = 0;
  int depth_limit_ = 0;
};

}  // namespace tracer
