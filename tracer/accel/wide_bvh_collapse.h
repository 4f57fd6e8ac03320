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
#include "tracer/geometry/box_lanes.h"

namespace tracer {

// The child boxes of one node in structure of arrays, one lane per child, so
// one pass of W-wide arithmetic tests all of them (box_lanes.h). Unused lanes
// hold an inverted box (lo = +inf, hi = -inf), which every ray misses.
//
// Float boxes, not quantised ones: boxes of a byte a plane (Ylitie, Karras &
// Laine 2017; a 128-byte node) were built, checked to hold the float boxes,
// and measured on 2026-12-16 (commit 973f2b8): 45.0 bytes a triangle on
// CornellBox-Water instead of 50.0, the same images, but the single rays'
// loops took 18-22% more instructions (the planes dequantised per ray) and the
// frame measured slower, with no gain on the million-triangle sphere
// (docs/design/wide-and-packets.md, "Compressed nodes").
template <int Width>
struct alignas(32) WideNode {
  static constexpr int kWidth = Width;
  BoxLanes<Width> boxes;
  uint32_t child[Width];  // inner child: its node index; leaf: its first leaf triangle
  uint32_t count[Width];  // leaf: its triangles (at least 1); inner child or unused lane: 0

  WideNode();
  bool operator==(const WideNode&) const = default;
};
static_assert(sizeof(WideNode<8>) == 256 && sizeof(WideNode<4>) == 128);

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
