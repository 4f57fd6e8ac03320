#include "app/io/scene_files.h"

#include <filesystem>
#include <iostream>

#include "tracer/scene/scene_reader.h"

#ifndef TRACELAB_SOURCE_SCENES
#define TRACELAB_SOURCE_SCENES "scenes"
#endif
#ifndef TRACELAB_SHARED_SCENES
#define TRACELAB_SHARED_SCENES "../shared/scenes"
#endif

namespace tracelab {

std::string default_scene_path() {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    for (const fs::path& candidate : {self.parent_path() / "../share/tracelab/scenes/default.obj",
                                      self.parent_path() / "scenes/default.obj"})
      if (fs::is_regular_file(candidate)) return candidate.lexically_normal().string();
  }
  return std::string(TRACELAB_SOURCE_SCENES) + "/default.obj";
}

std::string shared_scenes_dir() { return TRACELAB_SHARED_SCENES; }

std::shared_ptr<const tracer::Scene> load_scene(const std::string& path) {
  const std::string file = path.empty() ? default_scene_path() : path;
  return std::make_shared<const tracer::Scene>(tracer::load_scene_file(
      file,
      [](const std::string& warning) { std::cerr << "tracelab: warning: " << warning << "\n"; }));
}

}  // namespace tracelab
