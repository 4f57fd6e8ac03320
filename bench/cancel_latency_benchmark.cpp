// BM_CancelLatency/<stage>: how long a frame in flight takes to stop once a
// new request arrives (tracer::BackgroundRenderer, the viewer's render
// thread): from request() to the worker starting the new frame. The viewer
// promises a few milliseconds whatever the stage; row-threads has 768 threads
// to stop. Manual time: only the latency is timed, not the frames.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <thread>

#include "bench/benchmark_scenes.h"
#include "tracer/render/background_renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab::bench {
namespace {

void BM_CancelLatency(benchmark::State& state, const std::string& stage_name) {
  std::string error;
  const auto scene = load_scene(bundled_scene("default"), error);
  if (!scene) {
    state.SkipWithError(error.c_str());
    return;
  }
  const tracer::StagePreset* stage = tracer::find_stage(stage_name);
  tracer::RenderSettings settings;  // 1024x768: seconds to minutes for the slow stages
  settings.accel = stage->accel;
  settings.scheduler = stage->scheduler;
  tracer::BackgroundRenderer background;
  background.set_scene(scene);
  int variant = 0;
  for (auto _ : state) {
    settings.ambient = 0.1f + 0.01f * float(++variant % 2);  // a different frame each time
    const uint64_t slow = background.request(settings);
    while (background.progress().generation != slow || background.progress().pixels_done == 0)
      std::this_thread::yield();
    settings.bounces = 4 + variant % 2;
    const auto start = std::chrono::steady_clock::now();
    const uint64_t next = background.request(settings);
    while (background.progress().generation != next) std::this_thread::yield();
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
}

BENCHMARK_CAPTURE(BM_CancelLatency, sequential, std::string("sequential"))
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_CancelLatency, row_threads, std::string("row-threads"))
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(BM_CancelLatency, queue, std::string("queue"))
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_CancelLatency, octree, std::string("octree"))
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

}  // namespace
}  // namespace tracelab::bench
