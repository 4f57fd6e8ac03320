#pragma once
// The report's BVH (stage 5): an octree of axis-aligned boxes. Each box splits
// into 8 equal children; a triangle goes to every child it really overlaps;
// empty children are dropped. Subdivision stops at the depth limit, at
// max_leaf_triangles or fewer, when a box gets too small, when splitting
// two levels further would not part any of its triangles (copies of one
// triangle would otherwise fill 8^depth cells), or when the split would pass
// the tree's size budget (kOctreeBudgetPerTriangle). Exact copies of a
// triangle are left out: they never change a hit (distinct_triangles.h).
#include <cstdint>
#include <vector>

#include "tracer/accel/accel.h"
#include "tracer/accel/build_mode.h"
#include "tracer/accel/child_boxes.h"
#include "tracer/accel/intersector.h"
#include "tracer/accel/leaf_test.h"
#include "tracer/accel/leaf_triangles.h"
#include "tracer/geometry/aabb.h"
#include "tracer/scene/scene.h"

namespace tracer {

struct OctreeSettings {
  int bvh_depth = -1;          // depth limit; -1: auto_octree_depth(); 0: the root is the only leaf
  int max_leaf_triangles = 8;  // a box with this many or fewer triangles is a leaf
  float min_box_fraction = 1.0f / 4096.0f;  // stop below this share of the root's largest edge
  BuildMode build = BuildMode::sequential;
  int parallel_task_depth = 1;  // levels whose octants are executor tasks: 1, the root's 8 children
};

inline constexpr int kMaxOctreeDepth = 16;
// Nodes plus leaf triangle references, at most, per triangle of the scene.
// CornellBox-Water at depth 16 uses 8, default.obj at depth 8 with leaves of
// 2 uses 45; without the budget, default.obj at depth 16 with leaves of 1
// grew to 7,000 (36 M nodes and references) and a 10,000-triangle fan at
// depth 16 passed 7 GB (the stability bench's octree-pathological).
inline constexpr size_t kOctreeBudgetPerTriangle = 64;

// No deeper than the scene needs: surfaces (what meshes are) fill about 4^d
// cells at depth d, so d = log4(triangles / leaf size), rounded up, plus one.
int auto_octree_depth(size_t triangles, int max_leaf_triangles);

class OctreeBvh final : public Accel {
 public:
  struct Node {
    Aabb box;                 // the octree cell, padded (traversal tests the tighter child_boxes_)
    uint32_t first = 0;       // first child (inner node) or first entry of leaf_triangles() (leaf)
    uint32_t block = 0;       // inner: index into child_boxes_; leaf: 0
    uint32_t count : 26 = 0;  // children or triangles
    uint32_t is_leaf : 1 = 0;
    uint32_t depth : 5 = 0;  // root = 0
    bool operator==(const Node&) const = default;
  };

  OctreeBvh(const Scene& scene, const OctreeSettings& settings,
            Intersector intersector = Intersector::moller_trumbore);
  Hit closest_hit(const Ray& ray, TraversalCounters& counters) const override;
  bool occluded(const Ray& ray, TraversalCounters& counters) const override;
  AccelStats stats() const override;
  // Node i of nodes() is box i; each box is what the traversal tests for it
  // (the cell clipped to its triangles' bounds, padded), not the cell.
  TreeBoxes tree_boxes() const override;
  Hit closest_hit_visiting(const Ray& ray, TraversalCounters& counters,
                           VisitedBoxes& visited) const override;
  bool occluded_visiting(const Ray& ray, TraversalCounters& counters,
                         VisitedBoxes& visited) const override;

  // Breadth-first: a node's children are contiguous; the root is node 0.
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& leaf_triangles() const { return leaf_test_.triangles().order(); }
  bool same_tree(const OctreeBvh& other) const {
    return nodes_ == other.nodes_ && leaf_triangles() == other.leaf_triangles();
  }

 private:
  // The traversals, calling visit(node index) for each node they take up: a
  // no-op in closest_hit and occluded, so a frame's code is what it was.
  template <class Visit>
  Hit closest_hit_with(const Ray& ray, TraversalCounters& counters, Visit&& visit) const;
  template <class Visit>
  bool occluded_with(const Ray& ray, TraversalCounters& counters, Visit&& visit) const;

  std::vector<Node> nodes_;
  // What traversal tests: each inner node's children as cells clipped to the
  // bounds of their triangles, padded; and the same for the root.
  std::vector<ChildBoxes> child_boxes_;
  Aabb root_bounds_;
  // Every leaf's triangles, leaf after leaf (a triangle once per leaf it
  // overlaps), copied into rows so a leaf of 8 is one load-only 8-wide test:
  // a gather from the flat arrays costs more than the test.
  LeafTest<LeafTriangles> leaf_test_;
  int depth_limit_ = 0;
  int depth_ = 0;
};

}  // namespace tracer
