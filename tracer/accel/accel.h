#pragma once
// What every accel structure offers the shader: the closest hit and a
// yes/no occlusion test. Each structure is one file and one row of the table
// in stage_table.cpp.
#include <cstddef>
#include <cstdint>

#include "tracer/accel/tree_boxes.h"
#include "tracer/geometry/ray.h"
#include "tracer/geometry/ray_packet.h"

namespace tracer {

struct AccelStats {
  size_t nodes = 0;  // 0 for the brute-force structures
  size_t leaves = 0;
  size_t max_leaf_triangles = 0;
  size_t triangle_references = 0;  // a triangle in several leaves counts each time
  int depth = 0;                   // deepest leaf (root = 0)
  int depth_limit = 0;             // the limit the build used
  size_t bytes = 0;                // nodes, index lists and the triangle layout
};

class Accel {
 public:
  virtual ~Accel() = default;
  // The hit with the smallest (t, triangle id) for t > ray.t_min; ray.t_max is ignored.
  virtual Hit closest_hit(const Ray& ray, TraversalCounters& counters) const = 0;
  // True when some triangle is hit with ray.t_min < t < ray.t_max.
  virtual bool occluded(const Ray& ray, TraversalCounters& counters) const = 0;
  virtual AccelStats stats() const = 0;

  // hits[i] = closest_hit(packet.rays[i]) for i < packet.count, bit for bit.
  // This default traces them one by one; a structure with a packet kernel
  // overrides it and says so in traces_packets().
  virtual void closest_hit_packet(const RayPacket& packet, Hit* hits,
                                  TraversalCounters& counters) const {
    for (int i = 0; i < packet.count; ++i) hits[i] = closest_hit(packet.rays[i], counters);
  }
  // True when gathering rays into packets pays (closest_hit_packet is a real kernel).
  virtual bool traces_packets() const { return false; }

  // Bit i set when occluded(packet.rays[i]) for i < packet.count, bit for
  // bit: the shadow rays of a packet's hits to one light. This default tests
  // them one by one; a structure with an any-hit packet kernel overrides it
  // and says so in traces_shadow_packets().
  virtual uint32_t occluded_packet(const RayPacket& packet, TraversalCounters& counters) const {
    uint32_t mask = 0;
    for (int i = 0; i < packet.count; ++i)
      if (occluded(packet.rays[i], counters)) mask |= 1u << i;
    return mask;
  }
  virtual bool traces_shadow_packets() const { return false; }

  // For the inspector and the viewer's overlay, never in a frame: the
  // structure's boxes (tree_boxes.h), empty when it has no tree (flat,
  // nested, Embree); and closest_hit and occluded, bit for bit, that also
  // list the boxes the traversal visited, in order.
  virtual TreeBoxes tree_boxes() const { return {}; }
  virtual Hit closest_hit_visiting(const Ray& ray, TraversalCounters& counters,
                                   VisitedBoxes& /*visited*/) const {
    return closest_hit(ray, counters);
  }
  virtual bool occluded_visiting(const Ray& ray, TraversalCounters& counters,
                                 VisitedBoxes& /*visited*/) const {
    return occluded(ray, counters);
  }
};

}  // namespace tracer
