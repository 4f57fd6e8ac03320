#pragma once
// The traversal cost of every pixel: how many boxes and triangles all of its
// rays (primary, shadow, secondary) tested. The viewer shows it as a heat map,
// so a user can see where a structure is weak.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace tracer {

struct TraversalImage {
  int width = 0;
  int height = 0;
  std::vector<uint32_t> boxes;  // row 0 is the top row, as in Image
  std::vector<uint32_t> triangles;

  void resize(int w, int h) {
    width = w;
    height = h;
    boxes.assign(size_t(w) * size_t(h), 0);
    triangles.assign(size_t(w) * size_t(h), 0);
  }
  size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
};

}  // namespace tracer
