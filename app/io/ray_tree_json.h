#pragma once
// The JSON of `tracelab inspect --json`: one pixel's ray tree and each ray
// re-traced through every structure (tracer/render/ray_tree_retrace.h).
#include <string>
#include <vector>

#include "tracer/render/ray_tree.h"
#include "tracer/render/ray_tree_retrace.h"
#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracelab {

// {"scene", "pixel": [x, y], "accel", ..., "rays": [{"kind", "depth", "parent",
// "origin", "direction", "hit_triangle", "t", "shape", "material",
// "structures": {"flat": {"boxes", "triangles", "hit_triangle"}, ...}}, ...]}.
// Numbers that are not finite (a miss's t, a ray's t_max) are null.
std::string ray_tree_json(const tracer::Scene& scene, const tracer::RenderSettings& settings, int x,
                          int y, const tracer::RayTree& tree,
                          const std::vector<tracer::StructureRetrace>& structures);

}  // namespace tracelab
