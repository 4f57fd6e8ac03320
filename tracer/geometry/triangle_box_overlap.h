#pragma once
// Exact triangle/box overlap by the separating axis theorem: Akenine-Moller,
// "Fast 3D Triangle-Box Overlap Testing", JGT 2001. The octree puts a triangle
// only in the children it really overlaps, not every child its bounds touch.
#include <glm/vec3.hpp>

#include "tracer/geometry/aabb.h"

namespace tracer {

bool triangle_overlaps_box(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                           const Aabb& box);

}  // namespace tracer
