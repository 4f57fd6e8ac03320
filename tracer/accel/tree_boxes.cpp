#include "tracer/accel/tree_boxes.h"

#include <algorithm>

namespace tracer {

int TreeBoxes::max_depth() const {
  int deepest = 0;
  for (const TreeBox& b : boxes) deepest = std::max(deepest, b.depth);
  return deepest;
}

std::vector<uint32_t> TreeBoxes::in_depth_range(int min_depth, int max_depth) const {
  std::vector<uint32_t> picked;
  for (size_t i = 0; i < boxes.size(); ++i)
    if (boxes[i].depth >= min_depth && boxes[i].depth <= max_depth) picked.push_back(uint32_t(i));
  return picked;
}

}  // namespace tracer
