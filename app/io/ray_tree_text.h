#pragma once
// A pixel inspection in words, as `tracelab inspect` prints it and the
// viewer's Inspector window shows it: what each ray found, and each
// structure's cell of the side-by-side table.
#include <cstdint>
#include <string>
#include <vector>

#include "tracer/render/ray_tree.h"
#include "tracer/render/ray_tree_retrace.h"
#include "tracer/scene/scene.h"

namespace tracelab {

// "triangle 12, shape 'floor', material 'white'".
std::string triangle_text(const tracer::Scene& scene, uint32_t id);

// What the shader found along ray i: "t 1.25: triangle ...", "miss", "lit:
// ...", "occluded by triangle ...".
std::string found_text(const tracer::Scene& scene, const tracer::RayTree& tree,
                       const std::vector<tracer::StructureRetrace>& structures, size_t i);

// One structure's answer for ray i: boxes and triangles tested ("-" where it
// does not count them), and the triangle it hit or "miss"; shadow rays "lit",
// "occl", or the occluder flat names. A trailing "*" marks an answer that
// differs from the shader's.
struct RetraceCell {
  std::string boxes, triangles, found;
  bool differs = false;
};
RetraceCell retrace_cell(const tracer::StructureRetrace& column, const tracer::TracedRay& ray,
                         size_t i);

}  // namespace tracelab
