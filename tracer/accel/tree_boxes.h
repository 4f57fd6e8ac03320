#pragma once
// A tree structure's boxes as the inspector and the viewer's overlay see
// them: every node's box (what the traversal tests for it), its depth and,
// for a leaf, its triangles; and the boxes one ray visited, in order. The
// structures fill these only when asked (Accel::tree_boxes, and the
// *_visiting traversals): a frame never does.
#include <cstdint>
#include <vector>

#include "tracer/geometry/aabb.h"

namespace tracer {

inline constexpr uint32_t kNoParentBox = ~0u;

struct TreeBox {
  Aabb box;
  int depth = 0;                   // root = 0
  uint32_t parent = kNoParentBox;  // index in TreeBoxes::boxes
  uint32_t first_triangle = 0;     // leaf: its first entry of TreeBoxes::leaf_triangles
  uint32_t triangle_count = 0;     // leaf: its triangles (at least 1); inner node: 0
  bool is_leaf() const { return triangle_count > 0; }
};

struct TreeBoxes {
  std::vector<TreeBox> boxes;            // boxes[0] is the root; empty: no tree
  std::vector<uint32_t> leaf_triangles;  // triangle ids, leaf by leaf

  int max_depth() const;
  // The indices of the boxes with min_depth <= depth <= max_depth, in order.
  std::vector<uint32_t> in_depth_range(int min_depth, int max_depth) const;
};

// The boxes a ray's traversal took up, as indices into TreeBoxes::boxes, in
// the order it took them up: the root first, then every box the ray entered
// and no nearer hit had culled by the time its turn came.
using VisitedBoxes = std::vector<uint32_t>;

}  // namespace tracer
