#pragma once
// A pixel's ray tree traced again through every structure of accel_kinds(),
// each ray alone with fresh TraversalCounters: what each structure tested
// for that ray (boxes, triangles) and what it found. Primary, reflection and
// refraction rays ask closest_hit(), shadow rays occluded(), as the shader
// does. Side by side, one ray at a time, this is what each optimisation buys.
#include <cstdint>
#include <vector>

#include "tracer/accel/accel.h"
#include "tracer/render/ray_tree.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/stage_table.h"
#include "tracer/scene/scene.h"

namespace tracer {

// One ray of the tree through one structure.
struct RetracedRay {
  bool traced = false;         // false: the ray was not finite, and no structure saw it
  TraversalCounters counters;  // what this ray alone tested
  Hit hit;                     // closest_hit: primary, reflection and refraction rays
  bool occluded = false;       // occluded: shadow rays
  // Shadow rays, where the structure can say (flat): the lowest triangle id
  // in the way; kNoTriangle when nothing is or the structure cannot say.
  uint32_t occluder = kNoTriangle;
  // The boxes the traversal visited, in order: indices into the structure's
  // StructureRetrace::boxes (empty for a structure without a tree).
  VisitedBoxes visited;
};

struct StructureRetrace {
  const AccelKind* kind;
  std::vector<RetracedRay> rays;  // one per ray of the tree, in its order
  TreeBoxes boxes;                // the structure's boxes (Accel::tree_boxes)
};

// Every structure of accel_kinds(), in table order, built for the scene with
// settings' tree settings and triangle test (settings.accel plays no part).
std::vector<StructureRetrace> retrace_ray_tree(const Scene& scene, const RenderSettings& settings,
                                               const RayTree& tree);

// A ray's one answer for the tree: for a shadow ray, the flat structure's
// first occluder (kNoTriangle when lit); otherwise the triangle it hit.
// structures must hold a "flat" row (retrace_ray_tree's do).
uint32_t tree_triangle(const std::vector<StructureRetrace>& structures, const RayTree& tree,
                       size_t ray);

}  // namespace tracer
