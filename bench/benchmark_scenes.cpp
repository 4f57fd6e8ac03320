#include "bench/benchmark_scenes.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include "tracer/base/error.h"
#include "tracer/scene/generated_sphere.h"
#include "tracer/scene/obj_loader.h"

namespace tracelab::bench {

SceneFile bundled_scene(const std::string& name) {
  return {name, std::string(TRACELAB_SCENES_DIR) + "/" + name + ".obj", false};
}

SceneFile shared_scene(const std::string& name) {
  return {name, std::string(TRACELAB_SHARED_SCENES_DIR) + "/" + name + ".obj", true};
}

std::shared_ptr<const tracer::Scene> load_scene(const SceneFile& file, std::string& error) {
  struct Loaded {
    std::shared_ptr<const tracer::Scene> scene;
    std::string error;
  };
  // Benchmarks without ->Threads() all run on the main thread: no lock needed.
  static std::map<std::string, Loaded> cache;
  const auto [entry, first_use] = cache.try_emplace(file.path);
  Loaded& loaded = entry->second;
  if (first_use) {
    if (!std::filesystem::exists(file.path)) {
      loaded.error = file.path + " not found";
      if (file.shared) loaded.error += " (shared scenes are optional)";
    } else {
      try {
        const auto warn = [&](const std::string& warning) {
          std::fprintf(stderr, "bench: %s: %s\n", file.name.c_str(), warning.c_str());
        };
        loaded.scene = std::make_shared<const tracer::Scene>(tracer::load_obj(file.path, warn));
      } catch (const tracer::InputError& e) {
        loaded.error = e.what();
      }
    }
  }
  error = loaded.error;
  return loaded.scene;
}

std::shared_ptr<const tracer::Scene> generated_sphere(size_t triangles) {
  static std::map<size_t, std::shared_ptr<const tracer::Scene>> cache;
  auto& scene = cache[triangles];
  if (!scene) {
    tracer::SphereSettings sphere;
    sphere.triangles = triangles;
    scene = std::make_shared<const tracer::Scene>(tracer::generated_sphere_scene(sphere));
  }
  return scene;
}

}  // namespace tracelab::bench
