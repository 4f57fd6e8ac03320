// The parallel octree and SAH builds (std::async tasks) must give the
// sequential tree, every time. Built through the stage table, as the Renderer does, so the
// build mode is seen to reach the octree. In tracelab_thread_tests, which CI
// runs under ThreadSanitizer.
#include <memory>

#include <gtest/gtest.h>

#include "tests/test_scenes.h"
#include "tracer/octree_bvh.h"
#include "tracer/sah_bvh.h"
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

TEST(ParallelBuild, SahRepeatedEqualsSequential) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const AccelerationKind* sah = find_acceleration("sah");
  ASSERT_NE(sah, nullptr);
  RenderSettings settings;
  settings.build = BuildMode::sequential;
  const std::unique_ptr<Accelerator> sequential = sah->build(*scene, settings);
  const auto* sequential_tree = dynamic_cast<const SahBvh*>(sequential.get());
  ASSERT_NE(sequential_tree, nullptr);
  ASSERT_GT(sequential_tree->tree().pairs.size(), 1u);
  settings.build = BuildMode::parallel;
  for (int run = 0; run < 200; ++run) {
    const std::unique_ptr<Accelerator> parallel = sah->build(*scene, settings);
    const auto* parallel_tree = dynamic_cast<const SahBvh*>(parallel.get());
    ASSERT_NE(parallel_tree, nullptr);
    ASSERT_TRUE(parallel_tree->same_tree(*sequential_tree)) << "parallel build " << run;
  }
}

// Small chunks: dozens of tasks at once, nested, each partitioning its own
// range of the shared triangle array (what ThreadSanitizer should look at).
TEST(ParallelBuild, SahManySmallChunksEqualSequential) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  BinnedSahBuilder::Config config;
  config.min_chunk_triangles = 32;
  config.max_chunk_depth = 6;
  config.max_leaf_triangles = 2;
  const SahBvh sequential(*scene, config);
  config.build = BuildMode::parallel;
  for (int run = 0; run < 50; ++run)
    ASSERT_TRUE(SahBvh(*scene, config).same_tree(sequential)) << "parallel build " << run;
}

}  // namespace
}  // namespace tracer
