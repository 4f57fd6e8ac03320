#include "tracer/accel/leaf_triangles.h"

#include "tracer/accel/flat_triangles.h"

namespace tracer {

LeafTriangles::LeafTriangles(const Scene& scene, std::vector<uint32_t> order, BuildMode build)
    : order_(std::move(order)) {
  const size_t n = order_.size();
  stride_ = (n + 7 + 7) / 8 * 8;  // 7 lanes of padding, rounded to whole 32-byte rows
  rows_.assign(kRows * stride_, 0.0f);
  const auto fill = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const TriangleEdges t = triangle_edges(scene, order_[i]);
      for (int axis = 0; axis < 3; ++axis) {
        rows_[size_t(0 + axis) * stride_ + i] = t.v0[axis];
        rows_[size_t(3 + axis) * stride_ + i] = t.e1[axis];
        rows_[size_t(6 + axis) * stride_ + i] = t.e2[axis];
      }
    }
  };
  // A big layout in two halves, at once on a parallel executor.
  build_executor(build).for_each_range(0, n, n >= (1u << 16) ? (n + 1) / 2 : n, fill);
}

}  // namespace tracer
