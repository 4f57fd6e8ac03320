// A frame's CPU time (FrameStats::cpu_ms): the render threads' own clocks,
// summed, so it is above 0 for any real frame and never more than the wall
// time on every core the workers could use. In tracelab_thread_tests, which
// CI runs under ThreadSanitizer: the sum is taken from every worker.
#include <gtest/gtest.h>

#include <string>

#include "tests/test_scenes.h"
#include "tracer/render/renderer.h"

namespace tracer {
namespace {

TEST(FrameCpuTime, PositiveAndAtMostWallTimesCores) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Renderer renderer(scene);
  struct Case {
    const char* scheduler;
    int threads;
  };
  for (const Case c :
       {Case{"sequential", 1}, Case{"queue", 2}, Case{"tiles", 3}, Case{"row-threads", 0}}) {
    SCOPED_TRACE(std::string(c.scheduler) + ", " + std::to_string(c.threads) + " threads");
    RenderSettings s;
    s.width = 64;
    s.height = 48;
    s.accel = "octree";
    s.scheduler = c.scheduler;
    if (c.threads > 0) s.threads = c.threads;
    Image image;
    const FrameStats stats = renderer.render(s, image);
    EXPECT_GT(stats.cpu_ms, 0.0);
    EXPECT_GE(stats.cores, 1);
    EXPECT_LE(stats.cores, stats.threads);
    // Each worker's CPU clock advances at most as fast as the wall clock
    // while it runs; the slack covers the clocks' reading order only.
    EXPECT_LE(stats.cpu_ms, stats.render_ms * stats.cores * 1.1 + 0.05)
        << "render " << stats.render_ms << " ms on " << stats.cores << " cores";
    EXPECT_GT(stats.cpu_utilisation(), 0.0);
  }
}

}  // namespace
}  // namespace tracer
