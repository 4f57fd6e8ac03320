#pragma once
// Where the bundled scenes live, and loading a scene with warnings on stderr.
#include <memory>
#include <string>

#include "tracer/scene/scene.h"

namespace tracelab {

// scenes/default.obj next to the executable's install, else in the source tree.
std::string default_scene_path();
// Loads `path` (or the default scene when empty); warnings go to stderr.
std::shared_ptr<const tracer::Scene> load_scene(const std::string& path);

}  // namespace tracelab
