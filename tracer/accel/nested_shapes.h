#pragma once
// The report's scene layout (stages 1-3): a list of shapes, each a run of
// triangles with their own three corners. Brute force: every ray tests every
// triangle of every shape.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "tracer/accel/accel.h"
#include "tracer/accel/intersector.h"
#include "tracer/accel/leaf_test.h"
#include "tracer/geometry/triangle_intersect.h"
#include "tracer/geometry/watertight_intersect.h"
#include "tracer/scene/scene.h"

namespace tracer {

// A leaf layout (leaf_test.h): every triangle's corners, shape after shape,
// tested one at a time. The edges are formed per ray, as the report did,
// with the same float subtraction the other layouts do once at build time;
// the watertight test takes the corners as they are (no second copy).
struct CornerTriangles {
  struct Triangle {
    glm::vec3 v0, v1, v2;
    uint32_t id;
  };
  std::vector<Triangle> triangles;

  size_t bytes() const { return triangles.size() * sizeof(Triangle); }
  uint32_t id(uint32_t i) const { return triangles[i].id; }
  // Out of line, both loops, so each has the registers to itself: inlined
  // beside the watertight loop, this one kept 1 / det in memory (6% slower).
  [[gnu::noinline]] void closest_in_range(const Ray& ray, uint32_t first, uint32_t count,
                                          Hit& best) const {
    Hit nearest = best;  // in registers through the loop
    for (uint32_t i = first; i < first + count; ++i) {
      const Triangle& tri = triangles[i];
      TriangleHit h;
      if (intersect_triangle(ray, tri.v0, tri.v1 - tri.v0, tri.v2 - tri.v0, h) &&
          is_closer(h.t, tri.id, nearest))
        nearest = {h.t, tri.id, h.u, h.v};
    }
    best = nearest;
  }
  [[gnu::noinline]] uint32_t first_occluder_in_range(const Ray& ray, uint32_t first,
                                                     uint32_t count) const {
    const uint32_t end = first + count;
    for (uint32_t i = first; i < end; ++i) {
      const Triangle& tri = triangles[i];
      TriangleHit h;
      if (intersect_triangle(ray, tri.v0, tri.v1 - tri.v0, tri.v2 - tri.v0, h) && h.t < ray.t_max)
        return i;
    }
    return end;
  }
  bool intersect_watertight(const ShearedRay& ray, uint32_t i, TriangleHit& hit) const {
    const Triangle& tri = triangles[i];
    return intersect_triangle_watertight(ray, tri.v0, tri.v1, tri.v2, hit);
  }
};

class NestedShapes final : public Accel {
 public:
  explicit NestedShapes(const Scene& scene, Intersector intersector = Intersector::moller_trumbore);
  Hit closest_hit(const Ray& ray, TraversalCounters& counters) const override;
  bool occluded(const Ray& ray, TraversalCounters& counters) const override;
  AccelStats stats() const override;

 private:
  struct ShapeRange {
    uint32_t first;  // its first triangle in the leaf test's layout
    uint32_t count;
  };
  std::vector<ShapeRange> shapes_;
  LeafTest<CornerTriangles> leaf_test_;
};

}  // namespace tracer
