// The parallel octree build (std::async tasks) must give the sequential tree,
// every time. Built through the stage table, as the Renderer does, so the
// build mode is seen to reach the octree. In tracelab_thread_tests, which CI
// runs under ThreadSanitizer.
#include <memory>

#include <gtest/gtest.h>

#include "tests/test_scenes.h"
#include "tracer/octree_bvh.h"
#include "tracer/stage_table.h"

namespace tracer {
namespace {

TEST(ParallelBuild, RepeatedEqualsSequential) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const AccelerationKind* octree = find_acceleration("octree");
  ASSERT_NE(octree, nullptr);
  RenderSettings settings;
  settings.build = BuildMode::sequential;
  const std::unique_ptr<Accelerator> sequential = octree->build(*scene, settings);
  const auto* sequential_tree = dynamic_cast<const OctreeBvh*>(sequential.get());
  ASSERT_NE(sequential_tree, nullptr);
  ASSERT_GT(sequential_tree->nodes().size(), 1u);
  settings.build = BuildMode::parallel;
  for (int run = 0; run < 200; ++run) {
    const std::unique_ptr<Accelerator> parallel = octree->build(*scene, settings);
    const auto* parallel_tree = dynamic_cast<const OctreeBvh*>(parallel.get());
    ASSERT_NE(parallel_tree, nullptr);
    ASSERT_TRUE(parallel_tree->same_tree(*sequential_tree)) << "parallel build " << run;
  }
}

}  // namespace
}  // namespace tracer
