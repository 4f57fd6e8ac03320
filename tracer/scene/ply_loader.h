#pragma once
// PLY (ASCII, binary little- and big-endian), read with Debian's Assimp with
// no post-processing, so no vertex is welded, moved or reordered and faces
// keep the file's order; polygons are split as OBJ faces are
// (polygon_triangulation.h). What is read: the faces, and where present the
// vertex normals (a zero normal means none: that triangle is flat) and the
// vertex colours (each triangle diffuse with its corners' mean colour). PLY
// has no materials: everything else is the default grey diffuse material.
#include <string>

#include "tracer/scene/scene.h"
#include "tracer/scene/warning_sink.h"

namespace tracer {

// Throws InputError ("FILE: what") for a path that is no regular file, a
// malformed header or body (ply_structure.h: checked before Assimp
// allocates by what the file claims), an index out of range, NaN or
// out-of-range coordinates, or no triangles.
Scene load_ply(const std::string& path, const WarningSink& warn);

// The same from the file's bytes: what the fuzzer calls.
Scene parse_ply(const std::string& bytes, const std::string& path, const WarningSink& warn);

}  // namespace tracer
