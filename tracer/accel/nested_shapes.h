#pragma once
// The report's scene layout (stages 1-3): a list of shapes, each a list of
// triangles with their own three corners. Brute force: every ray tests every
// triangle of every shape.
#include <glm/vec3.hpp>
#include <vector>

#include "tracer/accel/accel.h"
#include "tracer/accel/intersector.h"
#include "tracer/scene/scene.h"

namespace tracer {

class NestedShapes final : public Accel {
 public:
  explicit NestedShapes(const Scene& scene, Intersector intersector = Intersector::moller_trumbore);
  Hit closest_hit(const Ray& ray, TraversalCounters& counters) const override;
  bool occluded(const Ray& ray, TraversalCounters& counters) const override;
  AccelStats stats() const override;

 private:
  struct Triangle {
    glm::vec3 v0, v1, v2;
    uint32_t id;
  };
  struct ShapeTriangles {
    std::vector<Triangle> triangles;
  };
  std::vector<ShapeTriangles> shapes_;
  bool watertight_;  // the corners are here already: no second copy
};

}  // namespace tracer
