#pragma once
// Wavefront OBJ + MTL, read with Debian's tinyobjloader after a line-by-line
// check that names the file and line of anything broken.
#include <string>

#include "tracer/scene/scene.h"
#include "tracer/scene/warning_sink.h"

namespace tracer {

// Throws InputError ("FILE:LINE: what") for a path that is no regular file, a
// malformed line, a NaN, infinite or out-of-range number, an out-of-range
// index, binary data, or a file with no triangle ("no triangles in FILE").
Scene load_obj(const std::string& path, const WarningSink& warn);

// The same from the file's bytes (`path` names it in messages and locates its
// MTL files): what the fuzzer calls.
Scene parse_obj(const std::string& bytes, const std::string& path, const WarningSink& warn);

}  // namespace tracer
