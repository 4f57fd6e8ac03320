#pragma once
// Writing a loaded scene as glTF and PLY, for the load bench to time the
// readers on the same triangles. Vertices are unwelded per (position,
// normal) pair, as both formats store one normal per vertex; triangles keep
// their ids. (The test of bit-for-bit images writes its files with
// scripts/write_scene_formats.py from the OBJ text instead.)
#include <string>

#include "tracer/scene/scene.h"

namespace tracelab {

enum class PlyEncoding { ascii, binary_little_endian, binary_big_endian };

// Throws tracer::OutputError naming the path when it cannot be written.
void write_ply(const tracer::Scene& scene, const std::string& path, PlyEncoding encoding);
// `binary`: one .glb; else a .gltf beside its .bin (path with ".bin" for ".gltf").
void write_gltf(const tracer::Scene& scene, const std::string& path, bool binary);

}  // namespace tracelab
