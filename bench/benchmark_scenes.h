#pragma once
// The OBJ scenes the traversal and build benchmarks run on. A scene is loaded
// on first use, not when the benchmarks are registered, so listing or
// filtering benchmarks stays instant and a missing shared scene only skips the
// benchmarks that need it.
#include <memory>
#include <string>

#include "tracer/scene/scene.h"

namespace tracelab::bench {

struct SceneFile {
  std::string name;  // as in benchmark names: "default", "CornellBox-Water"
  std::string path;
  bool shared;  // from TRACELAB_SHARED_SCENES_DIR, which some machines lack
};

// scenes/<name>.obj in this repository.
SceneFile bundled_scene(const std::string& name);
// <TRACELAB_SHARED_SCENES_DIR>/<name>.obj.
SceneFile shared_scene(const std::string& name);

// The scene, loaded once and kept for the whole run. When it is absent or
// broken, returns nullptr and sets `error` to a message for SkipWithError.
std::shared_ptr<const tracer::Scene> load_scene(const SceneFile& file, std::string& error);

// tracer::generated_sphere_scene() of about `triangles` triangles (the
// default radius and centre), made once per size and kept.
std::shared_ptr<const tracer::Scene> generated_sphere(size_t triangles);

}  // namespace tracelab::bench
