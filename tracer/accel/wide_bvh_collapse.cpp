#include "tracer/accel/wide_bvh_collapse.h"

#include <algorithm>

namespace tracer {

template <int Width>
WideNode<Width>::WideNode() {
  for (int lane = 0; lane < Width; ++lane) {
    child[lane] = 0;
    count[lane] = 0;
  }
}

namespace {

float half_area(const Aabb& box) {
  const glm::vec3 e = box.extent();
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

template <int Width>
class Collapse {
 public:
  Collapse(const BinaryBvh& binary, WideTree<Width>& out) : binary_(binary), out_(out) {}

  // Emits the wide node holding `inner`'s children (or the leaf `inner` itself
  // when the binary root is a leaf); returns its index.
  uint32_t emit(const BvhNode& inner, int depth) {
    BvhNode lanes[Width];
    int used = 0;
    if (inner.is_leaf()) {
      lanes[used++] = inner;
    } else {
      lanes[used++] = binary_.pairs[inner.first].child[0];
      lanes[used++] = binary_.pairs[inner.first].child[1];
    }
    // Open the largest inner child while a lane is free (ties: the first).
    while (used < Width) {
      int widest = -1;
      float widest_area = -1.0f;
      for (int i = 0; i < used; ++i)
        if (!lanes[i].is_leaf() && half_area(lanes[i].box) > widest_area) {
          widest = i;
          widest_area = half_area(lanes[i].box);
        }
      if (widest < 0) break;
      const BvhNodePair& pair = binary_.pairs[lanes[widest].first];
      lanes[widest] = pair.child[0];
      lanes[used++] = pair.child[1];
    }
    const uint32_t index = uint32_t(out_.nodes.size());
    out_.nodes.emplace_back();
    for (int lane = 0; lane < used; ++lane) {
      const BvhNode& child = lanes[lane];
      out_.nodes[index].boxes.set(lane, child.box);
      if (child.is_leaf()) {
        out_.nodes[index].child[lane] = child.first;
        out_.nodes[index].count[lane] = child.count;
        ++out_.leaves;
        out_.max_leaf_triangles = std::max<size_t>(out_.max_leaf_triangles, child.count);
        out_.depth = std::max(out_.depth, depth + 1);
      } else {
        const uint32_t grandchild = emit(child, depth + 1);  // may grow nodes: index, not reference
        out_.nodes[index].child[lane] = grandchild;
        out_.nodes[index].count[lane] = 0;
      }
    }
    return index;
  }

 private:
  const BinaryBvh& binary_;
  WideTree<Width>& out_;
};

}  // namespace

template <int Width>
WideTree<Width> collapse_binary_bvh(const BinaryBvh& binary) {
  WideTree<Width> out;
  if (binary.pairs.empty()) return out;
  out.nodes.reserve(binary.pairs.size() / (Width / 2) + 1);
  Collapse<Width>(binary, out).emit(binary.root(), 0);
  return out;
}

template struct WideNode<4>;
template struct WideNode<8>;
template WideTree<4> collapse_binary_bvh<4>(const BinaryBvh&);
template WideTree<8> collapse_binary_bvh<8>(const BinaryBvh&);

}  // namespace tracer
