#include "tracer/accel/leaf_triangles.h"

#include <future>
#include <system_error>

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
  // Half each on two threads for a big parallel build.
  if (build == BuildMode::parallel && n >= (1u << 16)) {
    try {
      std::future<void> first_half = std::async(std::launch::async, fill, size_t(0), n / 2);
      fill(n / 2, n);
      first_half.get();
      return;
    } catch (const std::system_error&) {
      // the system refused a thread: fill it all here
    }
  }
  fill(0, n);
}

}  // namespace tracer
