#pragma once
// Stage 4's layout: every triangle in one array indexed by id, stored as
// structure of arrays (v0, e1 = v1 - v0, e2 = v2 - v0) so the edges are formed
// once, not per ray.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "tracer/accel/accel.h"
#include "tracer/accel/intersector.h"
#include "tracer/accel/leaf_test.h"
#include "tracer/geometry/triangle_intersect.h"
#include "tracer/scene/scene.h"

namespace tracer {

// The form every structure stores a triangle in, computed once per triangle
// the same way everywhere so every structure feeds the test the same bits.
struct TriangleEdges {
  glm::vec3 v0;
  glm::vec3 e1;  // v1 - v0
  glm::vec3 e2;  // v2 - v0
};
inline TriangleEdges triangle_edges(const Scene& scene, uint32_t id) {
  const glm::vec3 v0 = scene.vertex(id, 0);
  return {v0, scene.vertex(id, 1) - v0, scene.vertex(id, 2) - v0};
}

// A leaf layout (leaf_test.h) whose leaf order is the id order, tested one
// triangle at a time with the scalar test, as the report's flat stage did.
struct FlatTriangleArrays {
  std::vector<glm::vec3> v0;
  std::vector<glm::vec3> e1;
  std::vector<glm::vec3> e2;

  explicit FlatTriangleArrays(const Scene& scene);
  size_t size() const { return v0.size(); }
  size_t bytes() const { return 3 * v0.size() * sizeof(glm::vec3); }
  uint32_t id(uint32_t i) const { return i; }
  // Out of line, both loops, so each has the registers to itself: inlined
  // beside the watertight loop, this one kept 1 / det in memory (6% slower).
  [[gnu::noinline]] void closest_in_range(const Ray& ray, uint32_t first, uint32_t count,
                                          Hit& best) const {
    Hit nearest = best;  // in registers through the loop
    for (uint32_t id = first; id < first + count; ++id) {
      TriangleHit h;
      if (intersect_triangle(ray, v0[id], e1[id], e2[id], h) && is_closer(h.t, id, nearest))
        nearest = {h.t, id, h.u, h.v};
    }
    best = nearest;
  }
  [[gnu::noinline]] uint32_t first_occluder_in_range(const Ray& ray, uint32_t first,
                                                     uint32_t count) const {
    const uint32_t end = first + count;
    for (uint32_t id = first; id < end; ++id) {
      TriangleHit h;
      if (intersect_triangle(ray, v0[id], e1[id], e2[id], h) && h.t < ray.t_max) return id;
    }
    return end;
  }
};

class FlatTriangles final : public Accel {
 public:
  explicit FlatTriangles(const Scene& scene,
                         Intersector intersector = Intersector::moller_trumbore);
  Hit closest_hit(const Ray& ray, TraversalCounters& counters) const override;
  bool occluded(const Ray& ray, TraversalCounters& counters) const override;
  AccelStats stats() const override;
  // What occluded() finds, by name: the lowest id in the way, kNoTriangle
  // when nothing is (`tracelab inspect` shows which triangle shadows a point).
  uint32_t first_occluder(const Ray& ray, TraversalCounters& counters) const;

 private:
  LeafTest<FlatTriangleArrays> leaf_test_;  // every triangle in one range, by id
};

}  // namespace tracer
