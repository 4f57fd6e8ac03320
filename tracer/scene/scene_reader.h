#pragma once
// Opening a scene file by its extension (case-insensitive): .obj (with its
// MTL files), .gltf and .glb (glTF 2.0), .ply. The readers: obj_loader.h,
// gltf_loader.h, ply_loader.h; what each reads: docs/design/scene-formats.md.
#include <string>
#include <string_view>

#include "tracer/scene/scene.h"
#include "tracer/scene/warning_sink.h"

namespace tracer {

// What the scene positional accepts, for help texts and errors.
inline constexpr std::string_view kSceneFormats =
    "Wavefront OBJ (.obj), glTF 2.0 (.gltf, .glb) or PLY (.ply)";

// Throws InputError for an unknown extension ("FILE: unknown scene format
// '.stl'; tracelab reads ...") and whatever the reader throws.
Scene load_scene_file(const std::string& path, const WarningSink& warn);

}  // namespace tracer
