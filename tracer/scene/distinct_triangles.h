#pragma once
// The scene's triangles less exact copies: a triangle whose three corners
// equal, bit for bit and in order, those of a triangle with a lower id. Such a
// copy never changes an answer: it meets every ray at the same distance as
// the original, so the closest hit (ties to the lower id) is the original's
// and an occlusion is an occlusion. A tree built over copies only repeats the
// work: a million copies of one triangle cost the octree seconds for one leaf.
#include <cstdint>
#include <vector>

#include "tracer/scene/scene.h"

namespace tracer {

// The ids of the triangles that copy no lower id, increasing.
std::vector<uint32_t> distinct_triangles(const Scene& scene);

}  // namespace tracer
