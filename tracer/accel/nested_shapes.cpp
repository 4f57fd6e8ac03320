#include "tracer/accel/nested_shapes.h"

namespace tracer {
namespace {

CornerTriangles shape_by_shape(const Scene& scene) {
  CornerTriangles out;
  out.triangles.reserve(scene.triangle_count());
  for (const Shape& shape : scene.shapes)
    for (uint32_t id : shape.triangles)
      out.triangles.push_back({scene.vertex(id, 0), scene.vertex(id, 1), scene.vertex(id, 2), id});
  return out;
}

}  // namespace

NestedShapes::NestedShapes(const Scene& scene, Intersector intersector)
    : leaf_test_(scene, shape_by_shape(scene), intersector) {
  shapes_.reserve(scene.shapes.size());
  uint32_t first = 0;
  for (const Shape& shape : scene.shapes) {
    shapes_.push_back({first, uint32_t(shape.triangles.size())});
    first += uint32_t(shape.triangles.size());
  }
}

Hit NestedShapes::closest_hit(const Ray& ray, TraversalCounters& counters) const {
  if (!is_traceable(ray)) return {};

  Hit best;
  const LeafRay leaf_ray = leaf_test_.prepare(ray);
  for (const ShapeRange& shape : shapes_) {
    counters.triangles_tested += shape.count;
    leaf_test_.closest(leaf_ray, shape.first, shape.count, best);
  }
  return best;
}

bool NestedShapes::occluded(const Ray& ray, TraversalCounters& counters) const {
  if (!is_traceable(ray)) return false;

  const LeafRay leaf_ray = leaf_test_.prepare(ray);
  for (const ShapeRange& shape : shapes_) {
    // One at a time up to the first that blocks the ray: that many were tested.
    const uint32_t end = shape.first + shape.count;
    const uint32_t blocker = leaf_test_.first_occluder(leaf_ray, shape.first, shape.count);
    counters.triangles_tested += (blocker < end ? blocker + 1 : end) - shape.first;
    if (blocker < end) return true;
  }
  return false;
}

AccelStats NestedShapes::stats() const {
  AccelStats s;
  s.bytes = shapes_.size() * sizeof(ShapeRange) + leaf_test_.bytes();
  s.triangle_references = leaf_test_.triangles().triangles.size();
  return s;
}

}  // namespace tracer
