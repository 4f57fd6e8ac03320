// BM_SahBuild/<sequential|parallel>/<scene>: tracer::SahBvh construction (the
// binned SAH build, then the leaf-ordered triangle arrays) with the default
// BinnedSahBuilder::Config, on CornellBox-Water (when the shared scenes are
// there) and a generated 1,000,000-triangle sphere. Before any time is taken,
// the parallel build must give the same tree as the sequential one.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench/benchmark_scenes.h"
#include "tracer/accel/build_mode.h"
#include "tracer/accel/sah_bvh.h"

namespace tracelab::bench {
namespace {

struct SahBuildCase {
  std::string scene_name;
  std::function<std::shared_ptr<const tracer::Scene>(std::string& error)> load;
  tracer::BuildMode mode = tracer::BuildMode::sequential;
  bool checked = false;
  std::string error;  // set: the benchmark skips with it
  tracer::AccelStats stats;
};

void sah_build(benchmark::State& state, SahBuildCase& c) {
  std::string error;
  const auto scene = c.load(error);
  if (!scene) {
    state.SkipWithError(error.c_str());
    return;
  }
  tracer::BinnedSahBuilder::Config config;
  config.build = c.mode;
  if (!c.checked) {
    c.checked = true;
    const tracer::SahBvh tree(*scene, config);
    c.stats = tree.stats();
    tracer::BinnedSahBuilder::Config sequential = config;
    sequential.build = tracer::BuildMode::sequential;
    if (c.mode == tracer::BuildMode::parallel &&
        !tree.same_tree(tracer::SahBvh(*scene, sequential)))
      c.error = "parallel SAH build of " + c.scene_name + " differs from the sequential one";
  }
  if (!c.error.empty()) {
    state.SkipWithError(c.error.c_str());
    return;
  }
  for (auto _ : state) {
    tracer::SahBvh tree(*scene, config);  // its destruction is timed too
    benchmark::DoNotOptimize(tree);
  }
  const double triangles = double(std::max<size_t>(scene->triangle_count(), 1));
  state.counters["triangles"] = double(scene->triangle_count());
  state.counters["nodes"] = double(c.stats.nodes);
  state.counters["depth"] = c.stats.depth;
  state.counters["bytes/tri"] = double(c.stats.bytes) / triangles;
}

bool register_sah_build_benchmarks() {
  std::vector<
      std::pair<std::string, std::function<std::shared_ptr<const tracer::Scene>(std::string&)>>>
      scenes;
  for (const SceneFile& file : {shared_scene("CornellBox-Water"), shared_scene("dragon")})
    scenes.emplace_back(file.name, [file](std::string& error) { return load_scene(file, error); });
  scenes.emplace_back("sphere-1M", [](std::string&) { return generated_sphere(1000000); });
  for (tracer::BuildMode mode : {tracer::BuildMode::sequential, tracer::BuildMode::parallel}) {
    for (const auto& [name, load] : scenes) {
      auto c = std::make_shared<SahBuildCase>();
      c->scene_name = name;
      c->load = load;
      c->mode = mode;
      benchmark::RegisterBenchmark(
          ("BM_SahBuild/" + std::string(tracer::build_mode_name(mode)) + "/" + name).c_str(),
          [c](benchmark::State& state) { sah_build(state, *c); })
          ->Unit(benchmark::kMillisecond)
          // The parallel build runs on the shared executor's threads: wall
          // time, and the whole process's CPU time.
          ->UseRealTime()
          ->MeasureProcessCPUTime();
    }
  }
  return true;
}

[[maybe_unused]] const bool registered = register_sah_build_benchmarks();

}  // namespace
}  // namespace tracelab::bench
