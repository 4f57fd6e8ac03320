#include "app/io/ray_tree_text.h"

#include <cstdio>

namespace tracelab {

std::string triangle_text(const tracer::Scene& scene, uint32_t id) {
  const tracer::TriangleIndices& t = scene.triangles[id];
  return "triangle " + std::to_string(id) + ", shape '" + scene.shapes[t.shape].name +
         "', material '" + scene.materials[t.material].name + "'";
}

std::string found_text(const tracer::Scene& scene, const tracer::RayTree& tree,
                       const std::vector<tracer::StructureRetrace>& structures, size_t i) {
  const tracer::TracedRay& r = tree.rays()[i];
  if (!r.traced) return "not traced: not finite";
  if (r.kind == tracer::RayKind::shadow) {
    if (!r.occluded) return "lit: nothing in the way of the light";
    const uint32_t occluder = tracer::tree_triangle(structures, tree, i);
    return occluder == tracer::kNoTriangle ? "occluded"
                                           : "occluded by " + triangle_text(scene, occluder);
  }
  if (!r.hit.found()) return "miss";
  char distance[32];
  std::snprintf(distance, sizeof distance, "t %.6g: ", double(r.hit.t));
  return distance + triangle_text(scene, r.hit.triangle);
}

RetraceCell retrace_cell(const tracer::StructureRetrace& column, const tracer::TracedRay& r,
                         size_t i) {
  const tracer::RetracedRay& c = column.rays[i];
  RetraceCell cell;
  if (!c.traced) return {"-", "-", "-", false};
  const bool counted = column.kind->counts_traversal;
  cell.boxes = counted ? std::to_string(c.counters.boxes_tested) : "-";
  cell.triangles = counted ? std::to_string(c.counters.triangles_tested) : "-";
  if (r.kind == tracer::RayKind::shadow) {
    cell.found = !c.occluded                         ? "lit"
                 : c.occluder != tracer::kNoTriangle ? std::to_string(c.occluder)
                                                     : "occl";
    cell.differs = c.occluded != r.occluded;
  } else {
    cell.found = c.hit.found() ? std::to_string(c.hit.triangle) : "miss";
    cell.differs = c.hit.triangle != r.hit.triangle;
  }
  if (cell.differs) cell.found += "*";
  return cell;
}

}  // namespace tracelab
