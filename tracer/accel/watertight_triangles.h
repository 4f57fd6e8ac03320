#pragma once
// Every triangle's three corners as stored in the scene, by triangle id: what
// the watertight test needs (v0 + e1 rounds, and two triangles sharing an edge
// must see the same corners). The leaf test (leaf_test.h) keeps one of these
// beside a structure's own layout when it runs the watertight test and the
// layout has no corners of its own, and tests its leaves' ids here; the
// structure's tree and layout are unchanged.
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

  // The watertight test on triangle id.
  bool intersect(const ShearedRay& ray, uint32_t id, TriangleHit& hit) const {
    const glm::vec3* c = &corners_[size_t(id) * 3];
    return intersect_triangle_watertight(ray, c[0], c[1], c[2], hit);
  }

 private:
  std::vector<glm::vec3> corners_;  // 3 per triangle
};

}  // namespace tracer
