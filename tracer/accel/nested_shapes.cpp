#include "tracer/accel/nested_shapes.h"

#include "tracer/geometry/triangle_intersect.h"
#include "tracer/geometry/watertight_intersect.h"

namespace tracer {

NestedShapes::NestedShapes(const Scene& scene, Intersector intersector)
    : watertight_(intersector == Intersector::watertight) {
  shapes_.reserve(scene.shapes.size());
  for (const Shape& shape : scene.shapes) {
    ShapeTriangles& out = shapes_.emplace_back();
    out.triangles.reserve(shape.triangles.size());
    for (uint32_t id : shape.triangles)
      out.triangles.push_back({scene.vertex(id, 0), scene.vertex(id, 1), scene.vertex(id, 2), id});
  }
}

Hit NestedShapes::closest_hit(const Ray& ray, TraversalCounters& counters) const {
  if (!is_traceable(ray)) return {};

  Hit best;
  const ShearedRay sheared = watertight_ ? ShearedRay(ray) : ShearedRay();
  for (const ShapeTriangles& shape : shapes_) {
    counters.triangles_tested += shape.triangles.size();
    for (const Triangle& tri : shape.triangles) {
      // The edges are formed here, as the report did, with the same float
      // subtraction the flat layout does once at build time.
      TriangleHit h;
      const bool hit = watertight_
                           ? intersect_triangle_watertight(sheared, tri.v0, tri.v1, tri.v2, h)
                           : intersect_triangle(ray, tri.v0, tri.v1 - tri.v0, tri.v2 - tri.v0, h);
      if (hit && is_closer(h.t, tri.id, best)) best = {h.t, tri.id, h.u, h.v};
    }
  }
  return best;
}

bool NestedShapes::occluded(const Ray& ray, TraversalCounters& counters) const {
  if (!is_traceable(ray)) return false;

  const ShearedRay sheared = watertight_ ? ShearedRay(ray) : ShearedRay();
  for (const ShapeTriangles& shape : shapes_) {
    for (const Triangle& tri : shape.triangles) {
      ++counters.triangles_tested;
      TriangleHit h;
      const bool hit = watertight_
                           ? intersect_triangle_watertight(sheared, tri.v0, tri.v1, tri.v2, h)
                           : intersect_triangle(ray, tri.v0, tri.v1 - tri.v0, tri.v2 - tri.v0, h);
      if (hit && h.t < ray.t_max) return true;
    }
  }
  return false;
}

AccelStats NestedShapes::stats() const {
  AccelStats s;
  s.bytes = shapes_.size() * sizeof(ShapeTriangles);
  for (const ShapeTriangles& shape : shapes_) {
    s.bytes += shape.triangles.size() * sizeof(Triangle);
    s.triangle_references += shape.triangles.size();
  }
  return s;
}

}  // namespace tracer
