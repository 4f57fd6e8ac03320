#pragma once
// glTF 2.0 (.gltf with its .bin files or data URIs, and .glb), read with
// Debian's tinygltf. What of glTF tracelab uses (docs/design/scene-formats.md):
//   - the triangles of every mesh a node of the scene instantiates, in
//     node order (depth first, children in order), primitive order and
//     index order: a triangle's id is that order, as in OBJ;
//   - POSITION and NORMAL, placed by the node's world transform;
//   - baseColorFactor as the diffuse colour (Kd), emissiveFactor (times
//     KHR_materials_emissive_strength) as emission (Ke); metallic 1 with
//     roughness 0 as a mirror reflecting KHR_materials_specular's colour,
//     else baseColorFactor (Ks); KHR_materials_transmission above 0 as glass
//     with KHR_materials_ior (default 1.5);
//   - the first node with a perspective camera as the default view, and
//     KHR_lights_punctual point lights as the scene's lights.
// Everything else (textures, skins, morph targets, animation, other
// extensions, ...) is ignored with one warning per feature.
#include <string>

#include "tracer/scene/scene.h"
#include "tracer/scene/warning_sink.h"

namespace tracer {

// Throws InputError ("FILE: what") for anything tracelab cannot read: not a
// regular file, malformed JSON or GLB chunks, an accessor outside its buffer,
// an index out of range, NaN or out-of-range coordinates, no triangles.
Scene load_gltf(const std::string& path, const WarningSink& warn);

// The same from the file's bytes (`path` names it in messages and locates
// its external buffers): what the fuzzer calls.
Scene parse_gltf(const std::string& bytes, const std::string& path, const WarningSink& warn);

}  // namespace tracer
