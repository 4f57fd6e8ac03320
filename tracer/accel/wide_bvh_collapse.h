#pragma once
// A W-wide BVH node and the collapse of a binary BVH into such nodes (Wald,
// Benthin & Boulos, "Getting Rid of Packets", IEEE RT 2008; Dammertz et al.,
// "Shallow Bounding Volume Hierarchies for Fast SIMD Ray Tracing", 2008):
// starting from a binary inner node's two children, the inner child of
// largest surface area is replaced by its two children until W children are
// reached or only leaves are left. The binary leaves become the wide leaves
// unchanged, so the triangle order (and leaf_triangles.h) is the binary one.
//
// The collapse is a sequential pure function of the binary tree: a parallel
// binary build (the same tree, binned_sah_builder.h) gives the same wide tree.
#include <cstdint>
#include <vector>

#include "tracer/accel/bvh_node.h"
#include "tracer/base/huge_page_vector.h"
#include "tracer/geometry/quantised_box_lanes.h"

namespace tracer {

// The child boxes of one node quantised to a byte a plane, one lane per
// child, so one pass of W-wide arithmetic dequantises and tests all of them
// (quantised_box_lanes.h); each dequantised box holds the binary tree's float
// box. The boxes fill the node's first 64-byte line (Width 8) and the
// children the second, so a node is two aligned lines: 128 bytes, where the
// float boxes made it 256. Unused lanes are clear in boxes.used, which every
// ray misses.
template <int Width>
struct alignas(Width * 8) WideNode {
  static constexpr int kWidth = Width;
  QuantisedBoxLanes<Width> boxes;
  uint32_t child[Width];  // inner child: its node index; leaf: its first leaf triangle
  // leaf: its triangles (at least 1; a depth limit may leave many); inner
  // child or unused lane: 0
  uint32_t count[Width];

  WideNode();
  bool operator==(const WideNode&) const = default;
};
static_assert(sizeof(WideNode<8>) == 128 && sizeof(WideNode<4>) == 96);

template <int Width>
struct WideTree {
  HugePageVector<WideNode<Width>> nodes;  // nodes[0] is the root; empty when nothing can be hit
  int depth = 0;                          // deepest wide leaf (children of the root: 1)
  size_t leaves = 0;
  size_t max_leaf_triangles = 0;
  bool operator==(const WideTree&) const = default;
};

template <int Width>
WideTree<Width> collapse_binary_bvh(const BinaryBvh& binary);

}  // namespace tracer
