#pragma once
// What every scene reader refuses, whatever the format: more triangles or
// vertices than tracelab holds (a file whose header or instancing claims
// billions is refused before memory runs out), and a scene too small for
// float ray arithmetic (as the OBJ loader, coordinate_range.h).
#include <algorithm>
#include <cstddef>
#include <sstream>
#include <string>

#include "tracer/base/error.h"
#include "tracer/geometry/coordinate_range.h"
#include "tracer/scene/scene.h"

namespace tracer {

// 2^28 triangles are 8 GiB of TriangleIndices, a third of this machine's memory.
inline constexpr size_t kMaxSceneTriangles = size_t(1) << 28;
inline constexpr size_t kMaxSceneVertices = size_t(3) << 28;

// Throws InputError unless the scene is at least kMinSceneExtent across.
inline void check_scene_extent(const Scene& scene) {
  const glm::vec3 extent = scene.bounds().extent();
  const float size = std::max({extent.x, extent.y, extent.z});
  if (!(size >= kMinSceneExtent)) {
    std::ostringstream text;
    text << scene.source << ": the scene is " << size
         << " across; float ray arithmetic needs at least 1e-12 (scale it up)";
    throw InputError(text.str());
  }
}

}  // namespace tracer
