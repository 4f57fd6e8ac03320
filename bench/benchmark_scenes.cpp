#include "bench/benchmark_scenes.h"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <map>
#include <vector>

#include "tracer/error.h"
#include "tracer/obj_loader.h"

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
  if (scene) return scene;
  // rings x 2 rings quads, two triangles each: 4 rings^2 triangles.
  const int rings = std::max(2, int(std::lround(std::sqrt(double(triangles) / 4.0))));
  const float pi = 3.14159265f;
  const auto point = [&](int ring, int segment) {
    const float theta = pi * float(ring) / float(rings);
    const float phi = 2.0f * pi * float(segment) / float(2 * rings);
    return glm::vec3(0.0f, 0.5f, 0.0f) + 0.3f * glm::vec3(std::sin(theta) * std::cos(phi),
                                                           std::cos(theta),
                                                           std::sin(theta) * std::sin(phi));
  };
  std::vector<glm::vec3> corners;
  corners.reserve(size_t(rings) * size_t(2 * rings) * 6);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < 2 * rings; ++j) {
      corners.insert(corners.end(), {point(i, j), point(i + 1, j), point(i + 1, j + 1)});
      corners.insert(corners.end(), {point(i, j), point(i + 1, j + 1), point(i, j + 1)});
    }
  scene = std::make_shared<const tracer::Scene>(tracer::make_triangle_scene(
      corners, "generated sphere, " + std::to_string(corners.size() / 3) + " triangles"));
  return scene;
}

}  // namespace tracelab::bench
