#pragma once
// The binary BVH's node, 32 bytes: a box and two indices (the layout of
// madmann91/bvh and of Wald's 2007 builder). The two children of an inner node
// sit side by side in one 64-byte pair, so one cache line holds both boxes the
// traversal tests next.
#include <cstdint>
#include <vector>

#include "tracer/base/huge_page_vector.h"
#include "tracer/geometry/aabb.h"

namespace tracer {

struct BvhNode {
  Aabb box;            // padded bounds of every triangle below
  uint32_t first = 0;  // inner: the pair holding its children; leaf: its first triangle
  uint32_t count = 0;  // leaf: its triangles (at least 1); inner: 0
  bool is_leaf() const { return count > 0; }
  bool operator==(const BvhNode&) const = default;
};
static_assert(sizeof(BvhNode) == 32, "two nodes must fill one 64-byte cache line");

struct alignas(64) BvhNodePair {
  BvhNode child[2];
  bool operator==(const BvhNodePair&) const = default;
};

// What a builder hands the traversal: the node pairs and the triangle order.
// pairs[0].child[0] is the root (child[1] is unused); every other pair holds
// the two children of one inner node. Leaf ranges index triangle_order.
struct BinaryBvh {
  HugePageVector<BvhNodePair> pairs;     // empty for a scene with nothing to hit
  std::vector<uint32_t> triangle_order;  // triangle ids, leaf by leaf
  int depth = 0;                         // deepest leaf (root = 0)

  const BvhNode& root() const { return pairs[0].child[0]; }
  bool operator==(const BinaryBvh&) const = default;
};

}  // namespace tracer
