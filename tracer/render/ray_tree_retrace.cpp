#include "tracer/render/ray_tree_retrace.h"

#include <cstring>
#include <memory>

#include "tracer/accel/flat_triangles.h"

namespace tracer {

std::vector<StructureRetrace> retrace_ray_tree(const Scene& scene, const RenderSettings& settings,
                                               const RayTree& tree) {
  std::vector<StructureRetrace> structures;
  for (const AccelKind& kind : accel_kinds()) {
    const std::unique_ptr<Accel> accel = kind.build(scene, settings);
    // The one structure that can name the triangle in a shadow ray's way.
    const auto* flat = dynamic_cast<const FlatTriangles*>(accel.get());
    StructureRetrace column{&kind, {}, accel->tree_boxes()};
    column.rays.reserve(tree.rays().size());
    for (const TracedRay& traced : tree.rays()) {
      RetracedRay r;
      r.traced = traced.traced;
      if (!r.traced) {
        column.rays.push_back(r);
        continue;
      }
      if (traced.kind != RayKind::shadow) {
        r.hit = accel->closest_hit_visiting(traced.ray, r.counters, r.visited);
      } else if (flat) {
        r.occluder = flat->first_occluder(traced.ray, r.counters);
        r.occluded = r.occluder != kNoTriangle;
      } else {
        r.occluded = accel->occluded_visiting(traced.ray, r.counters, r.visited);
      }
      column.rays.push_back(r);
    }
    structures.push_back(std::move(column));
  }
  return structures;
}

uint32_t tree_triangle(const std::vector<StructureRetrace>& structures, const RayTree& tree,
                       size_t ray) {
  const TracedRay& traced = tree.rays()[ray];
  if (traced.kind != RayKind::shadow) return traced.hit.triangle;
  for (const StructureRetrace& column : structures)
    if (std::strcmp(column.kind->name, "flat") == 0) return column.rays[ray].occluder;
  return kNoTriangle;
}

}  // namespace tracer
