#pragma once
// Every triangle's three corners as stored in the scene, by triangle id: what
// the watertight test needs (v0 + e1 rounds, and two triangles sharing an edge
// must see the same corners). A structure built with --intersector watertight
// keeps one of these beside its own layout and tests its leaves' ids here
// instead of with its Moller-Trumbore layout; its tree is unchanged.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "tracer/geometry/ray.h"
#include "tracer/geometry/watertight_intersect.h"
#include "tracer/scene/scene.h"

namespace tracer {

class WatertightTriangles {
 public:
  explicit WatertightTriangles(const Scene& scene) {
    const uint32_t n = uint32_t(scene.triangle_count());
    corners_.reserve(size_t(n) * 3);
    for (uint32_t id = 0; id < n; ++id)
      for (int corner = 0; corner < 3; ++corner) corners_.push_back(scene.vertex(id, corner));
  }

  size_t bytes() const { return corners_.size() * sizeof(glm::vec3); }

  // The closest-hit step: test triangle id, keep it if nearer.
  void test_closest(const ShearedRay& ray, uint32_t id, Hit& best) const {
    TriangleHit h;
    const glm::vec3* c = &corners_[size_t(id) * 3];
    if (intersect_triangle_watertight(ray, c[0], c[1], c[2], h) && is_closer(h.t, id, best))
      best = {h.t, id, h.u, h.v};
  }
  bool test_occluded(const ShearedRay& ray, uint32_t id, float t_max) const {
    TriangleHit h;
    const glm::vec3* c = &corners_[size_t(id) * 3];
    return intersect_triangle_watertight(ray, c[0], c[1], c[2], h) && h.t < t_max;
  }
  // A leaf's triangles, by their ids.
  void closest_of(const ShearedRay& ray, const uint32_t* ids, uint32_t count, Hit& best) const {
    for (uint32_t i = 0; i < count; ++i) test_closest(ray, ids[i], best);
  }
  bool any_of(const ShearedRay& ray, const uint32_t* ids, uint32_t count, float t_max) const {
    for (uint32_t i = 0; i < count; ++i)
      if (test_occluded(ray, ids[i], t_max)) return true;
    return false;
  }

 private:
  std::vector<glm::vec3> corners_;  // 3 per triangle
};

}  // namespace tracer
