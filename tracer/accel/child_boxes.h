#pragma once
// An octree node's child boxes for one 8-lane slab test (box_lanes.h): each
// child sits in the lane of its octant, so the traversal can visit them in
// octant order; empty octants keep the inverted box that every ray misses.
#include <cstdint>

#include "tracer/geometry/aabb.h"
#include "tracer/geometry/box_lanes.h"

namespace tracer {

struct ChildBoxes {
  static constexpr int kWidth = 8;
  BoxLanes<kWidth> lanes;
  uint32_t occupied = 0;  // bit per lane that holds a box

  void set(int lane, const Aabb& box) {
    occupied |= 1u << lane;
    lanes.set(lane, box);
  }
};

}  // namespace tracer
