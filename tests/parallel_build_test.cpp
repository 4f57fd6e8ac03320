// The parallel octree and SAH builds (on the shared parallel executor) must give the
// sequential tree, every time. Built through the stage table, as the Renderer does, so the
// build mode is seen to reach the octree. In tracelab_thread_tests, which CI
// runs under ThreadSanitizer.
#include <gtest/gtest.h>

#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/accel/octree_bvh.h"
#include "tracer/accel/sah_bvh.h"
#include "tracer/accel/wide_bvh.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

TEST(ParallelBuild, RepeatedEqualsSequential) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const AccelKind* octree = find_accel("octree");
  ASSERT_NE(octree, nullptr);
  RenderSettings settings;
  settings.build = BuildMode::sequential;
  const std::unique_ptr<Accel> sequential = octree->build(*scene, settings);
  const auto* sequential_tree = dynamic_cast<const OctreeBvh*>(sequential.get());
  ASSERT_NE(sequential_tree, nullptr);
  ASSERT_GT(sequential_tree->nodes().size(), 1u);
  settings.build = BuildMode::parallel;
  for (int run = 0; run < 200; ++run) {
    const std::unique_ptr<Accel> parallel = octree->build(*scene, settings);
    const auto* parallel_tree = dynamic_cast<const OctreeBvh*>(parallel.get());
    ASSERT_NE(parallel_tree, nullptr);
    ASSERT_TRUE(parallel_tree->same_tree(*sequential_tree)) << "parallel build " << run;
  }
}

TEST(ParallelBuild, SahRepeatedEqualsSequential) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const AccelKind* sah = find_accel("sah");
  ASSERT_NE(sah, nullptr);
  RenderSettings settings;
  settings.build = BuildMode::sequential;
  const std::unique_ptr<Accel> sequential = sah->build(*scene, settings);
  const auto* sequential_tree = dynamic_cast<const SahBvh*>(sequential.get());
  ASSERT_NE(sequential_tree, nullptr);
  ASSERT_GT(sequential_tree->tree().pairs.size(), 1u);
  settings.build = BuildMode::parallel;
  for (int run = 0; run < 200; ++run) {
    const std::unique_ptr<Accel> parallel = sah->build(*scene, settings);
    const auto* parallel_tree = dynamic_cast<const SahBvh*>(parallel.get());
    ASSERT_NE(parallel_tree, nullptr);
    ASSERT_TRUE(parallel_tree->same_tree(*sequential_tree)) << "parallel build " << run;
  }
}

// The wide tree is collapsed from the binary one on one thread: the same
// binary tree gives the same wide tree, node for node.
TEST(ParallelBuild, WideRepeatedEqualsSequential) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const AccelKind* wide = find_accel("wide");
  ASSERT_NE(wide, nullptr);
  RenderSettings settings;
  settings.build = BuildMode::sequential;
  const std::unique_ptr<Accel> sequential = wide->build(*scene, settings);
  const auto* sequential_tree = dynamic_cast<const WideBvh<kWideBvhWidth>*>(sequential.get());
  ASSERT_NE(sequential_tree, nullptr);
  ASSERT_GT(sequential_tree->tree().nodes.size(), 1u);
  settings.build = BuildMode::parallel;
  for (int run = 0; run < 200; ++run) {
    const std::unique_ptr<Accel> parallel = wide->build(*scene, settings);
    const auto* parallel_tree = dynamic_cast<const WideBvh<kWideBvhWidth>*>(parallel.get());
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

// Big enough that the top nodes are binned by two threads and the leaf
// arrays are filled by two (binned_sah_builder.cpp, sah_bvh.cpp).
TEST(ParallelBuild, SahBigSceneEqualsSequential) {
  std::vector<glm::vec3> corners;
  const int cells = 270;  // 2 * 270^2 = 145,800 triangles
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      const auto height = [](int x, int y) { return 0.01f * float((x * 13 + y * 7) % 11); };
      const glm::vec3 p00(float(i), height(i, j), float(j)),
          p10(float(i + 1), height(i + 1, j), float(j));
      const glm::vec3 p01(float(i), height(i, j + 1), float(j + 1));
      const glm::vec3 p11(float(i + 1), height(i + 1, j + 1), float(j + 1));
      corners.insert(corners.end(), {p00, p10, p11, p00, p11, p01});
    }
  const Scene scene = make_triangle_scene(corners, "height field");
  BinnedSahBuilder::Config config;
  const SahBvh sequential(scene, config);
  config.build = BuildMode::parallel;
  for (int run = 0; run < 3; ++run)
    ASSERT_TRUE(SahBvh(scene, config).same_tree(sequential)) << "parallel build " << run;
}

}  // namespace
}  // namespace tracer
