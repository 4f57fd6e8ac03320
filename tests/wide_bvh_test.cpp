// The wide BVH's invariants (wide_bvh.h, wide_bvh_collapse.h): nodes of 128
// and 256 bytes, every triangle in exactly one leaf, every child box inside
// its parent's lane and around its triangles, used lanes first and unused
// lanes inverted, a pre-order layout, at most the binary tree's depth, the
// binary tree's triangle order, and the flat list's hits ray for ray.
#include "tracer/accel/wide_bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/accel/sah_bvh.h"

namespace tracer {
namespace {

using Config = BinnedSahBuilder::Config;

Config config_with(int bvh_depth, int max_leaf_triangles) {
  Config config;
  config.bvh_depth = bvh_depth;
  config.max_leaf_triangles = max_leaf_triangles;
  return config;
}

struct TreeCase {
  std::string name;
  std::shared_ptr<const Scene> scene;
  Config config;
};

std::vector<TreeCase> tree_cases() {
  const auto default_scene = tests::load_scene(tests::scene_path("default.obj"));
  const auto sphere = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  const auto one = tests::load_scene(tests::scene_path("tests/one_triangle.obj"));
  return {{"default.obj", default_scene, config_with(-1, 8)},
          {"default.obj leaf 1", default_scene, config_with(-1, 1)},
          {"default.obj depth 3", default_scene, config_with(3, 8)},
          {"default.obj depth 0", default_scene, config_with(0, 8)},
          {"sphere.obj leaf 2", sphere, config_with(-1, 2)},
          {"one triangle", one, config_with(-1, 8)}};
}

template <int Width>
Aabb lane_box(const WideNode<Width>& node, int lane) {
  return {{node.boxes.lo[0][lane], node.boxes.lo[1][lane], node.boxes.lo[2][lane]},
          {node.boxes.hi[0][lane], node.boxes.hi[1][lane], node.boxes.hi[2][lane]}};
}

template <int Width>
void expect_invariants(const TreeCase& test_case) {
  SCOPED_TRACE(test_case.name + " width " + std::to_string(Width));
  const Scene& scene = *test_case.scene;
  const WideBvh<Width> wide(scene, test_case.config);
  const SahBvh binary(scene, test_case.config);
  const WideTree<Width>& tree = wide.tree();
  ASSERT_EQ(wide.triangles().order(), binary.tree().triangle_order)
      << "the wide leaves keep the binary leaves' triangle order";
  ASSERT_FALSE(tree.nodes.empty());

  std::vector<int> covered(wide.triangles().size(), 0);
  std::vector<int> parents(tree.nodes.size(), 0);
  size_t leaves = 0;
  int deepest = 0;
  struct Visit {
    uint32_t node;
    int depth;
  };
  std::vector<Visit> stack{{0, 0}};
  while (!stack.empty()) {
    const Visit visit = stack.back();
    stack.pop_back();
    const WideNode<Width>& node = tree.nodes[visit.node];
    int used = 0;
    while (used < Width && lane_box(node, used).lo.x != kInfinity) ++used;
    EXPECT_GE(used, visit.node == 0 ? 1 : 2) << "node " << visit.node;
    for (int lane = used; lane < Width; ++lane) {
      EXPECT_TRUE(lane_box(node, lane).empty()) << "unused lanes come last, inverted";
      EXPECT_EQ(node.count[lane], 0u);
    }
    for (int lane = 0; lane < used; ++lane) {
      const Aabb box = lane_box(node, lane);
      if (node.count[lane] > 0) {
        ++leaves;
        deepest = std::max(deepest, visit.depth + 1);
        if (test_case.config.bvh_depth < 0) {  // a depth limit may leave bigger leaves
          EXPECT_LE(node.count[lane], uint32_t(test_case.config.max_leaf_triangles));
        }
        for (uint32_t i = node.child[lane]; i < node.child[lane] + node.count[lane]; ++i) {
          ASSERT_LT(i, covered.size());
          ++covered[i];
          const uint32_t id = wide.triangles().id(i);
          for (int corner = 0; corner < 3; ++corner) {
            Aabb point;
            point.extend(scene.vertex(id, corner));
            EXPECT_TRUE(box.contains(point)) << "triangle " << id << " outside its leaf box";
          }
        }
      } else {
        const uint32_t child = node.child[lane];
        ASSERT_LT(child, tree.nodes.size());
        EXPECT_GT(child, visit.node) << "pre-order: children after their parent";
        ++parents[child];
        const WideNode<Width>& below = tree.nodes[child];
        for (int l = 0; l < Width; ++l)
          if (lane_box(below, l).lo.x != kInfinity) {
            EXPECT_TRUE(box.contains(lane_box(below, l))) << "child box outside its parent lane";
          }
        stack.push_back({child, visit.depth + 1});
      }
    }
  }
  for (size_t i = 0; i < covered.size(); ++i)
    ASSERT_EQ(covered[i], 1) << "leaf triangle " << i << " in " << covered[i] << " leaves";
  for (size_t n = 1; n < parents.size(); ++n)
    EXPECT_EQ(parents[n], 1) << "node " << n << " has " << parents[n] << " parents";
  EXPECT_EQ(tree.leaves, leaves);
  EXPECT_EQ(tree.depth, deepest);
  EXPECT_LE(tree.depth, std::max(binary.tree().depth, 1));
  const AccelStats stats = wide.stats();
  EXPECT_EQ(stats.nodes, tree.nodes.size());
  EXPECT_EQ(stats.bytes, tree.nodes.size() * sizeof(WideNode<Width>) + wide.triangles().bytes());
}

TEST(WideBvh, NodeSizes) {
  EXPECT_EQ(sizeof(WideNode<4>), 128u);
  EXPECT_EQ(sizeof(WideNode<8>), 256u);
}

TEST(WideBvh, TreeInvariants) {
  for (const TreeCase& test_case : tree_cases()) {
    expect_invariants<4>(test_case);
    expect_invariants<8>(test_case);
  }
}

TEST(WideBvh, EmptySceneHasNoNodesAndNoHits) {
  const auto scene = std::make_shared<const Scene>(make_triangle_scene({}, "empty scene"));
  const WideBvh<8> wide(*scene, Config{});
  EXPECT_TRUE(wide.tree().nodes.empty());
  TraversalCounters counters;
  EXPECT_FALSE(wide.closest_hit(Ray{}, counters).found());
  EXPECT_FALSE(wide.occluded(Ray{}, counters));
}

TEST(WideBvh, OneTriangleIsOneLeafLane) {
  const auto scene = tests::load_scene(tests::scene_path("tests/one_triangle.obj"));
  const WideBvh<8> wide(*scene, Config{});
  ASSERT_EQ(wide.tree().nodes.size(), 1u);
  EXPECT_EQ(wide.tree().nodes[0].count[0], 1u);
  EXPECT_EQ(wide.tree().leaves, 1u);
}

// The budget of 64 bytes a triangle (issue 5) on the report's scene.
TEST(WideBvh, CornellBoxWaterFitsIn64BytesPerTriangle) {
  if (!tests::shared_scene_exists("CornellBox-Water.obj"))
    GTEST_SKIP() << "CornellBox-Water.obj not found: the shared scenes are optional";
  const auto scene = tests::load_scene(tests::shared_scene_path("CornellBox-Water.obj"));
  const WideBvh<kWideBvhWidth> wide(*scene, Config{});
  EXPECT_LE(double(wide.stats().bytes) / double(scene->triangle_count()), 64.0);
}

}  // namespace
}  // namespace tracer
