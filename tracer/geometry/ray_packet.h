#pragma once
// Up to 8 rays traced together (a 4x2 block of primary rays): one traversal
// fetches each node once for all of them (Wald, Slusallek, Benthin & Wagner,
// "Interactive Rendering with Coherent Ray Tracing", 2001). Each ray's hit is
// still exactly its own: the same box culling against its own best hit and
// the same triangle arithmetic, so packets change the speed, never the image.
#include "tracer/geometry/ray.h"

namespace tracer {

struct RayPacket {
  static constexpr int kSize = 8;
  Ray rays[kSize];
  int count = 0;  // rays in use, from lane 0
};

}  // namespace tracer
