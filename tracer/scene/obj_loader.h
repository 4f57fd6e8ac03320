#pragma once
// Wavefront OBJ + MTL, read with Debian's tinyobjloader after a line-by-line
// check that names the file and line of anything broken.
#include <functional>
#include <string>

#include "tracer/scene/scene.h"

namespace tracer {

// Called once per tolerated problem (missing MTL, unknown material).
using WarningSink = std::function<void(const std::string&)>;

// Throws InputError ("FILE:LINE: what") for a missing file, a malformed line,
// a NaN or infinite number, or an out-of-range index.
Scene load_obj(const std::string& path, const WarningSink& warn);

}  // namespace tracer
