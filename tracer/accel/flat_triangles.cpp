#include "tracer/accel/flat_triangles.h"

namespace tracer {

FlatTriangleArrays::FlatTriangleArrays(const Scene& scene) {
  const size_t n = scene.triangle_count();
  v0.resize(n);
  e1.resize(n);
  e2.resize(n);
  for (uint32_t id = 0; id < n; ++id) {
    const TriangleEdges t = triangle_edges(scene, id);
    v0[id] = t.v0;
    e1[id] = t.e1;
    e2[id] = t.e2;
  }
}

FlatTriangles::FlatTriangles(const Scene& scene, Intersector intersector) : triangles_(scene) {
  if (intersector == Intersector::watertight)
    watertight_ = std::make_unique<WatertightTriangles>(scene);
}

Hit FlatTriangles::closest_hit(const Ray& ray, TraversalCounters& counters) const {
  if (!is_traceable(ray)) return {};

  Hit best;
  const uint32_t n = uint32_t(triangles_.size());
  counters.triangles_tested += n;
  if (watertight_) {
    const ShearedRay sheared(ray);
    for (uint32_t id = 0; id < n; ++id) watertight_->test_closest(sheared, id, best);
  } else {
    for (uint32_t id = 0; id < n; ++id) triangles_.test_closest(ray, id, best);
  }
  return best;
}

bool FlatTriangles::occluded(const Ray& ray, TraversalCounters& counters) const {
  if (!is_traceable(ray)) return false;

  const uint32_t n = uint32_t(triangles_.size());
  const ShearedRay sheared = watertight_ ? ShearedRay(ray) : ShearedRay();
  for (uint32_t id = 0; id < n; ++id) {
    ++counters.triangles_tested;
    if (watertight_ ? watertight_->test_occluded(sheared, id, ray.t_max)
                    : triangles_.test_occluded(ray, id))
      return true;
  }
  return false;
}

AccelStats FlatTriangles::stats() const {
  AccelStats s;
  s.bytes = triangles_.bytes() + (watertight_ ? watertight_->bytes() : 0);
  s.triangle_references = triangles_.size();
  return s;
}

}  // namespace tracer
