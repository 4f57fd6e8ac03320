#pragma once
// Stage 4's layout: every triangle in one array indexed by id, stored as
// structure of arrays (v0, e1 = v1 - v0, e2 = v2 - v0) so the edges are formed
// once, not per ray. The octree copies its leaves' triangles from it.
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "tracer/accel/accel.h"
#include "tracer/accel/intersector.h"
#include "tracer/accel/watertight_triangles.h"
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

struct FlatTriangleArrays {
  std::vector<glm::vec3> v0;
  std::vector<glm::vec3> e1;
  std::vector<glm::vec3> e2;

  explicit FlatTriangleArrays(const Scene& scene);
  size_t size() const { return v0.size(); }
  size_t bytes() const { return 3 * v0.size() * sizeof(glm::vec3); }
  // The closest-hit step every structure shares: test one triangle, keep it if nearer.
  void test_closest(const Ray& ray, uint32_t id, Hit& best) const {
    TriangleHit h;
    if (intersect_triangle(ray, v0[id], e1[id], e2[id], h) && is_closer(h.t, id, best))
      best = {h.t, id, h.u, h.v};
  }
  bool test_occluded(const Ray& ray, uint32_t id) const {
    TriangleHit h;
    return intersect_triangle(ray, v0[id], e1[id], e2[id], h) && h.t < ray.t_max;
  }
};

class FlatTriangles final : public Accel {
 public:
  explicit FlatTriangles(const Scene& scene,
                         Intersector intersector = Intersector::moller_trumbore);
  Hit closest_hit(const Ray& ray, TraversalCounters& counters) const override;
  bool occluded(const Ray& ray, TraversalCounters& counters) const override;
  AccelStats stats() const override;

 private:
  FlatTriangleArrays triangles_;
  std::unique_ptr<const WatertightTriangles> watertight_;  // null: Moller-Trumbore
};

}  // namespace tracer
