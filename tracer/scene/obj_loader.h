#pragma once
// Wavefront OBJ + MTL, read with Debian's tinyobjloader after a line-by-line
// check that names the file and line of anything broken.
#include <functional>
#include <string>

#include "tracer/scene/scene.h"

namespace tracer {

// Called once per tolerated problem (missing MTL, unknown material).
using WarningSink = std::function<void(const std::string&)>;

// Throws InputError ("FILE:LINE: what") for a path that is no regular file, a
// malformed line, a NaN, infinite or out-of-range number, an out-of-range
// index, binary data, or a file with no triangle ("no triangles in FILE").
Scene load_obj(const std::string& path, const WarningSink& warn);

// The same from the file's bytes (`path` names it in messages and locates its
// MTL files): what the fuzzer calls.
Scene parse_obj(const std::string& bytes, const std::string& path, const WarningSink& warn);

}  // namespace tracer
