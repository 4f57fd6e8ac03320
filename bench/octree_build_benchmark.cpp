// BM_OctreeBuild/<sequential|parallel>/<scene>: tracer::OctreeBvh construction
// with the default OctreeSettings. Before any time is taken, the parallel
// build must give the same tree as the sequential one (build_mode.h promises
// it; the report's parallel build lost a box).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench/benchmark_scenes.h"
#include "tracer/accel/build_mode.h"
#include "tracer/accel/octree_bvh.h"

namespace tracelab::bench {
namespace {

// One build mode on one scene, checked on the first run: google benchmark
// calls a benchmark function several times while it picks an iteration count.
struct BuildCase {
  BuildCase(SceneFile scene_file, tracer::BuildMode build_mode)
      : file(std::move(scene_file)), mode(build_mode) {}

  SceneFile file;
  tracer::BuildMode mode;
  bool checked = false;
  std::string error;  // set: the benchmark skips with it
  tracer::AccelStats stats;
};

std::string check(BuildCase& c, const tracer::Scene& scene,
                  const tracer::OctreeSettings& settings) {
  const tracer::OctreeBvh tree(scene, settings);
  c.stats = tree.stats();
  if (c.mode == tracer::BuildMode::sequential) return {};
  tracer::OctreeSettings sequential = settings;
  sequential.build = tracer::BuildMode::sequential;
  if (tree.same_tree(tracer::OctreeBvh(scene, sequential))) return {};
  return std::string("parallel octree build of ") + c.file.name +
         " differs from the sequential one (nodes or leaf lists)";
}

void octree_build(benchmark::State& state, BuildCase& c) {
  std::string error;
  const auto scene = load_scene(c.file, error);
  if (!scene) {
    state.SkipWithError(error.c_str());
    return;
  }
  tracer::OctreeSettings settings;
  settings.build = c.mode;
  if (!c.checked) {
    c.checked = true;
    c.error = check(c, *scene, settings);
  }
  if (!c.error.empty()) {
    state.SkipWithError(c.error.c_str());
    return;
  }
  for (auto _ : state) {
    tracer::OctreeBvh tree(*scene, settings);  // its destruction is timed too
    benchmark::DoNotOptimize(tree);
  }
  state.counters["triangles"] = double(scene->triangle_count());
  state.counters["nodes"] = double(c.stats.nodes);
  state.counters["depth"] = c.stats.depth;
  state.counters["refs/tri"] =
      double(c.stats.triangle_references) / double(std::max<size_t>(scene->triangle_count(), 1));
}

bool register_octree_build_benchmarks() {
  const std::vector<SceneFile> scenes = {bundled_scene("default"), shared_scene("CornellBox-Water"),
                                         shared_scene("dragon")};
  for (tracer::BuildMode mode : {tracer::BuildMode::sequential, tracer::BuildMode::parallel}) {
    for (const SceneFile& file : scenes) {
      auto c = std::make_shared<BuildCase>(file, mode);
      const std::string name =
          std::string("BM_OctreeBuild/") + tracer::build_mode_name(mode) + "/" + file.name;
      benchmark::RegisterBenchmark(name.c_str(),
                                   [c](benchmark::State& state) { octree_build(state, *c); })
          ->Unit(benchmark::kMillisecond)
          // The parallel build works on the shared executor's threads:
          // iterations are counted in wall time (the main thread's CPU time
          // misses the workers'), and CPU is the whole process's.
          ->UseRealTime()
          ->MeasureProcessCPUTime();
    }
  }
  return true;
}

[[maybe_unused]] const bool registered = register_octree_build_benchmarks();

}  // namespace
}  // namespace tracelab::bench
