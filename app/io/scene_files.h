#pragma once
// Where the bundled scenes live, and loading a scene with warnings on stderr.
#include <memory>
#include <string>

#include "tracer/scene/scene.h"

namespace tracelab {

// scenes/default.obj next to the executable's install, else in the source tree.
std::string default_scene_path();
// The shared meshes beside the checkout (../shared/scenes, as configured);
// it may not exist, and whoever uses it skips what is absent.
std::string shared_scenes_dir();
// Loads `path` (or the default scene when empty); warnings go to stderr.
std::shared_ptr<const tracer::Scene> load_scene(const std::string& path);

}  // namespace tracelab
