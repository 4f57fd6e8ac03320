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

FlatTriangles::FlatTriangles(const Scene& scene, Intersector intersector)
    : leaf_test_(scene, FlatTriangleArrays(scene), intersector) {}

Hit FlatTriangles::closest_hit(const Ray& ray, TraversalCounters& counters) const {
  if (!is_traceable(ray)) return {};

  Hit best;
  const uint32_t n = uint32_t(leaf_test_.triangles().size());
  counters.triangles_tested += n;
  leaf_test_.closest(leaf_test_.prepare(ray), 0, n, best);
  return best;
}

bool FlatTriangles::occluded(const Ray& ray, TraversalCounters& counters) const {
  return first_occluder(ray, counters) != kNoTriangle;
}

uint32_t FlatTriangles::first_occluder(const Ray& ray, TraversalCounters& counters) const {
  if (!is_traceable(ray)) return kNoTriangle;

  const uint32_t n = uint32_t(leaf_test_.triangles().size());
  // One at a time up to the first that blocks the ray: that many were tested.
  const uint32_t blocker = leaf_test_.first_occluder(leaf_test_.prepare(ray), 0, n);
  counters.triangles_tested += blocker < n ? blocker + 1 : n;
  return blocker < n ? blocker : kNoTriangle;  // leaf position = id in this layout
}

AccelStats FlatTriangles::stats() const {
  AccelStats s;
  s.bytes = leaf_test_.bytes();
  s.triangle_references = leaf_test_.triangles().size();
  return s;
}

}  // namespace tracer
