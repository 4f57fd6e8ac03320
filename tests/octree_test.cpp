// The octree's invariants (octree_bvh.h): children inside their parent, every
// overlapped triangle in the leaf it overlaps, the depth and leaf-size limits,
// the parallel build giving the same tree, and the closest-hit order holding
// for triangles that sit in several leaves.
#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "tests/test_scenes.h"
#include "tracer/flat_triangles.h"
#include "tracer/nested_shapes.h"
#include "tracer/octree_bvh.h"
#include "tracer/stage_table.h"
#include "tracer/triangle_box_overlap.h"

namespace tracer {
namespace {

using Node = OctreeBvh::Node;

OctreeSettings octree_settings(int max_depth, int max_leaf_triangles = 8) {
  OctreeSettings settings;
  settings.max_depth = max_depth;
  settings.max_leaf_triangles = max_leaf_triangles;
  return settings;
}

float largest_edge(const Aabb& box) {
  const glm::vec3 e = box.extent();
  return std::max({e.x, e.y, e.z});
}

// A scene no mesh makes on purpose: a thousand small triangles on a grid, and
// a fan of slivers sharing one vertex in a corner, so leaves get crowded.
Scene crowded_scene() {
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j) {
      const glm::vec3 p(float(i) * 0.1f, float(j) * 0.1f, 0.05f * float((i * 7 + j * 3) % 5));
      corners.insert(corners.end(), {p, p + glm::vec3(0.08f, 0.0f, 0.0f), p + glm::vec3(0.0f, 0.08f, 0.02f)});
    }
  for (int k = 0; k < 64; ++k) {
    const float a = 0.02f * float(k);
    corners.insert(corners.end(), {glm::vec3(0.0f), glm::vec3(std::cos(a), std::sin(a), 0.3f),
                                   glm::vec3(std::cos(a + 0.01f), std::sin(a + 0.01f), 0.3f)});
  }
  return make_triangle_scene(corners, "crowded");
}

struct TreeCase {
  std::string name;
  std::shared_ptr<const Scene> scene;
  OctreeSettings settings;
};

std::vector<TreeCase> tree_cases() {
  const auto default_scene = tests::load_scene(tests::scene_path("default.obj"));
  const auto sphere = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  const auto crowded = std::make_shared<const Scene>(crowded_scene());
  return {{"default.obj auto depth", default_scene, octree_settings(-1)},
          {"default.obj depth 8 leaf 2", default_scene, octree_settings(8, 2)},
          {"sphere.obj depth 6 leaf 1", sphere, octree_settings(6, 1)},
          {"crowded depth 10 leaf 4", crowded, octree_settings(10, 4)},
          {"crowded depth 16 leaf 1", crowded, octree_settings(16, 1)}};
}

TEST(Octree, ChildrenInsideParent) {
  for (const TreeCase& c : tree_cases()) {
    SCOPED_TRACE(c.name);
    const OctreeBvh tree(*c.scene, c.settings);
    const std::vector<Node>& nodes = tree.nodes();
    ASSERT_FALSE(nodes.empty());
    EXPECT_EQ(nodes[0].depth, 0u);
    EXPECT_TRUE(nodes[0].box.contains(c.scene->bounds()));
    for (size_t i = 0; i < nodes.size(); ++i) {
      const Node& parent = nodes[i];
      if (parent.is_leaf) continue;
      ASSERT_GE(parent.count, 1u) << "node " << i;
      ASSERT_LE(parent.count, 8u) << "node " << i;
      ASSERT_LE(parent.first + parent.count, nodes.size()) << "node " << i;
      ASSERT_GT(parent.first, i) << "node " << i << ": breadth-first order";
      for (uint32_t c = parent.first; c < parent.first + parent.count; ++c) {
        EXPECT_TRUE(parent.box.contains(nodes[c].box)) << "node " << c << " of parent " << i;
        EXPECT_EQ(nodes[c].depth, parent.depth + 1) << "node " << c;
      }
    }
  }
}

TEST(Octree, EveryOverlappedTriangleReachable) {
  for (const TreeCase& c : tree_cases()) {
    SCOPED_TRACE(c.name);
    const Scene& scene = *c.scene;
    const OctreeBvh tree(scene, c.settings);
    std::vector<Aabb> triangle_bounds(scene.triangle_count());
    for (uint32_t id = 0; id < scene.triangle_count(); ++id)
      for (int corner = 0; corner < 3; ++corner) triangle_bounds[id].extend(scene.vertex(id, corner));

    std::vector<bool> in_some_leaf(scene.triangle_count(), false);
    int missing = 0;
    for (const Node& node : tree.nodes()) {
      if (!node.is_leaf) continue;
      const auto first = tree.leaf_triangles().begin() + node.first;
      const std::set<uint32_t> listed(first, first + node.count);
      EXPECT_EQ(listed.size(), size_t(node.count)) << "a leaf lists a triangle twice";
      for (uint32_t id : listed) in_some_leaf.at(id) = true;
      for (uint32_t id = 0; id < scene.triangle_count(); ++id) {
        const Aabb& b = triangle_bounds[id];
        const bool bounds_overlap = b.lo.x <= node.box.hi.x && b.hi.x >= node.box.lo.x &&
                                    b.lo.y <= node.box.hi.y && b.hi.y >= node.box.lo.y &&
                                    b.lo.z <= node.box.hi.z && b.hi.z >= node.box.lo.z;
        if (!bounds_overlap || listed.count(id)) continue;
        if (!triangle_overlaps_box(scene.vertex(id, 0), scene.vertex(id, 1), scene.vertex(id, 2),
                                   node.box))
          continue;
        if (++missing <= 5)
          ADD_FAILURE() << "triangle " << id << " overlaps the leaf at depth " << node.depth
                        << " but is not in its list";
      }
    }
    EXPECT_EQ(missing, 0);
    for (uint32_t id = 0; id < scene.triangle_count(); ++id)
      EXPECT_TRUE(in_some_leaf[id]) << "triangle " << id << " is in no leaf";
  }
}

TEST(Octree, DepthLimitRespected) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  for (int limit = 0; limit <= 8; ++limit) {
    SCOPED_TRACE("depth limit " + std::to_string(limit));
    const OctreeBvh tree(*scene, octree_settings(limit));
    const AccelerationStats stats = tree.stats();
    EXPECT_EQ(stats.depth_limit, limit);
    EXPECT_LE(stats.depth, limit);
    unsigned deepest = 0;
    for (const Node& node : tree.nodes()) deepest = std::max(deepest, unsigned(node.depth));
    EXPECT_LE(int(deepest), limit);
    EXPECT_EQ(int(deepest), stats.depth);
    if (limit == 0) {
      ASSERT_EQ(tree.nodes().size(), 1u);
      EXPECT_TRUE(tree.nodes()[0].is_leaf);
      EXPECT_EQ(size_t(tree.nodes()[0].count), scene->triangle_count());
      std::vector<uint32_t> all(scene->triangle_count());
      for (uint32_t id = 0; id < all.size(); ++id) all[id] = id;
      EXPECT_EQ(tree.leaf_triangles(), all);
    }
  }
  // Beyond kMaxOctreeDepth the limit is clamped, not trusted.
  const OctreeBvh deep(*scene, octree_settings(kMaxOctreeDepth + 10));
  EXPECT_EQ(deep.stats().depth_limit, kMaxOctreeDepth);
}

TEST(Octree, LeafSizeRespected) {
  for (const TreeCase& c : tree_cases()) {
    SCOPED_TRACE(c.name);
    const OctreeBvh tree(*c.scene, c.settings);
    const std::vector<Node>& nodes = tree.nodes();
    ASSERT_FALSE(nodes.empty());
    // Stored boxes are padded; the root's padding tells by how much.
    const float root_edge = largest_edge(c.scene->bounds());
    const float margin = 0.5f * (largest_edge(nodes[0].box) - root_edge);
    const float tiny = root_edge * c.settings.min_box_fraction;
    const int limit = tree.stats().depth_limit;
    for (size_t i = 0; i < nodes.size(); ++i) {
      const Node& node = nodes[i];
      if (!node.is_leaf || node.count <= uint32_t(c.settings.max_leaf_triangles)) continue;
      const float edge = largest_edge(node.box) - 2.0f * margin;
      EXPECT_TRUE(int(node.depth) == limit || edge < tiny * 1.01f)
          << "leaf " << i << " holds " << node.count << " triangles at depth " << node.depth
          << " (limit " << limit << ") with edge " << edge << " (tiny: " << tiny << ")";
    }
    EXPECT_LE(tree.stats().max_leaf_triangles, c.scene->triangle_count());
  }
}

TEST(Octree, AutoDepthGrowsWithTriangles) {
  for (int leaf : {1, 8, 64}) {
    SCOPED_TRACE("leaf size " + std::to_string(leaf));
    for (size_t n = 0; n <= size_t(leaf); ++n) EXPECT_EQ(auto_octree_depth(n, leaf), 0) << n;
    int previous = 0;
    for (size_t n = 1; n <= 100'000'000; n = n * 3 / 2 + 1) {
      const int depth = auto_octree_depth(n, leaf);
      EXPECT_GE(depth, previous) << n << " triangles";
      EXPECT_LE(depth, kMaxOctreeDepth) << n << " triangles";
      previous = depth;
    }
    EXPECT_GT(auto_octree_depth(1'000'000, leaf), auto_octree_depth(1'000, leaf));
  }
  EXPECT_GE(auto_octree_depth(2, 0), 1) << "a leaf size of 0 counts as 1";
}

TEST(Octree, ParallelBuildEqualsSequential) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  // Each setting changes where the std::async tasks stop and how deep they go.
  struct Setting {
    int max_depth;
    int parallel_task_depth;
  };
  const Setting settings[] = {{-1, 2}, {-1, 1}, {3, 3}, {8, 2}};
  for (const Setting& setting : settings) {
    OctreeSettings octree = octree_settings(setting.max_depth);
    octree.parallel_task_depth = setting.parallel_task_depth;
    const OctreeBvh sequential(*scene, octree);
    octree.build = BuildMode::parallel;
    for (int run = 0; run < 50; ++run) {
      const OctreeBvh parallel(*scene, octree);
      ASSERT_TRUE(parallel.same_tree(sequential))
          << "run " << run << ", max_depth " << setting.max_depth << ", parallel_task_depth "
          << setting.parallel_task_depth;
    }
  }
}

// A big triangle lies over a grid of small ones and so sits in many leaves;
// it has the highest id, so neither visiting order nor the id tie-break can
// hide a leaf that skips it.
TEST(Octree, TriangleInSeveralLeavesStillClosest) {
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      const glm::vec3 p(float(i) * 0.25f - 2.0f, float(j) * 0.25f - 2.0f, -0.01f * float(i + j));
      corners.insert(corners.end(), {p, p + glm::vec3(0.2f, 0.0f, 0.0f), p + glm::vec3(0.0f, 0.2f, 0.0f)});
    }
  corners.insert(corners.end(), {glm::vec3(-20.0f, -20.0f, 0.5f), glm::vec3(20.0f, -20.0f, 0.2f),
                                 glm::vec3(0.0f, 20.0f, 0.8f)});
  const Scene scene = make_triangle_scene(corners, "big over small");
  const uint32_t big = uint32_t(scene.triangle_count() - 1);
  const FlatTriangles flat(scene);
  for (int depth : {2, 4, 6}) {
    SCOPED_TRACE("depth " + std::to_string(depth));
    const OctreeBvh tree(scene, octree_settings(depth, 1));
    int leaves_with_big = 0;
    for (const Node& node : tree.nodes())
      if (node.is_leaf)
        for (uint32_t i = node.first; i < node.first + node.count; ++i)
          leaves_with_big += tree.leaf_triangles()[i] == big;
    ASSERT_GT(leaves_with_big, 4) << "the test needs the big triangle in several leaves";
    for (int y = 0; y < 41; ++y)
      for (int x = 0; x < 41; ++x) {
        const Ray ray{{float(x) * 0.1f - 2.0f, float(y) * 0.1f - 2.0f, 5.0f},
                      {0.01f * float(x - 20), 0.013f * float(y - 20), -1.0f}, 0.0f, kInfinity};
        TraversalCounters counters;
        const Hit expected = flat.closest_hit(ray, counters);
        const Hit got = tree.closest_hit(ray, counters);
        ASSERT_EQ(expected.triangle, big) << "x " << x << " y " << y;
        ASSERT_EQ(got.triangle, expected.triangle) << "x " << x << " y " << y;
        ASSERT_EQ(got.t, expected.t);
      }
  }
}

TEST(Octree, TieBreaksToLowerId) {
  // Two identical triangles (ids 1 and 2) plus others, so the tree has leaves.
  std::vector<glm::vec3> corners{{-3.0f, -3.0f, -2.0f}, {-2.5f, -3.0f, -2.0f}, {-3.0f, -2.5f, -2.0f}};
  const glm::vec3 a(-1.0f, -1.0f, 0.0f), b(1.0f, -1.0f, 0.0f), c(0.0f, 1.0f, 0.0f);
  corners.insert(corners.end(), {a, b, c, a, b, c});
  for (int k = 0; k < 40; ++k) {
    const glm::vec3 p(float(k % 8) * 0.7f - 3.0f, float(k / 8) * 0.7f - 3.0f, -1.0f);
    corners.insert(corners.end(), {p, p + glm::vec3(0.3f, 0.0f, 0.0f), p + glm::vec3(0.0f, 0.3f, 0.0f)});
  }
  const Scene scene = make_triangle_scene(corners, "coplanar twins");
  std::vector<std::unique_ptr<Accelerator>> structures;
  for (const AccelerationKind& kind : acceleration_kinds())
    for (int depth : {0, 2, 6}) {
      RenderSettings settings;
      settings.bvh_depth = depth;
      settings.leaf_size = 1;
      structures.push_back(kind.build(scene, settings));
    }
  for (int y = -3; y <= 3; ++y)
    for (int x = -3; x <= 3; ++x) {
      const Ray ray{{0.1f * float(x), 0.1f * float(y), 3.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, kInfinity};
      for (const auto& structure : structures) {
        TraversalCounters counters;
        EXPECT_EQ(structure->closest_hit(ray, counters).triangle, 1u) << "x " << x << " y " << y;
      }
    }
}

}  // namespace
}  // namespace tracer
