// The octree's invariants (octree_bvh.h): children inside their parent, every
// overlapped triangle in the leaf it overlaps, the depth and leaf-size limits,
// the parallel build giving the same tree, and the closest-hit order holding
// for triangles that sit in several leaves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/accel/flat_triangles.h"
#include "tracer/accel/octree_bvh.h"
#include "tracer/geometry/triangle_box_overlap.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

using Node = OctreeBvh::Node;

OctreeSettings octree_settings(int bvh_depth, int max_leaf_triangles = 8) {
  OctreeSettings settings;
  settings.bvh_depth = bvh_depth;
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
      corners.insert(corners.end(),
                     {p, p + glm::vec3(0.08f, 0.0f, 0.0f), p + glm::vec3(0.0f, 0.08f, 0.02f)});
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
  for (const TreeCase& test_case : tree_cases()) {
    SCOPED_TRACE(test_case.name);
    const OctreeBvh tree(*test_case.scene, test_case.settings);
    const std::vector<Node>& nodes = tree.nodes();
    ASSERT_FALSE(nodes.empty());
    EXPECT_EQ(nodes[0].depth, 0u);
    EXPECT_TRUE(nodes[0].box.contains(test_case.scene->bounds()));
    for (size_t i = 0; i < nodes.size(); ++i) {
      const Node& parent = nodes[i];
      if (parent.is_leaf) continue;
      ASSERT_GE(parent.count, 1u) << "node " << i;
      ASSERT_LE(parent.count, 8u) << "node " << i;
      ASSERT_LE(parent.first + parent.count, nodes.size()) << "node " << i;
      ASSERT_GT(parent.first, i) << "node " << i << ": breadth-first order";
      for (uint32_t child = parent.first; child < parent.first + parent.count; ++child) {
        EXPECT_TRUE(parent.box.contains(nodes[child].box))
            << "node " << child << " of parent " << i;
        EXPECT_EQ(nodes[child].depth, parent.depth + 1) << "node " << child;
      }
    }
  }
}

// Stored boxes are the cells clipped to what their triangles reach, then
// padded by a margin for traversal (octree_bvh.cpp). The root's box is the
// scene's bounds padded once, so it tells the margin.
float traversal_margin(const OctreeBvh& tree, const Scene& scene) {
  const Aabb& root = tree.nodes().at(0).box;
  const Aabb bounds = scene.bounds();
  const glm::vec3 grown = glm::max(bounds.lo - root.lo, root.hi - bounds.hi);
  return std::max({grown.x, grown.y, grown.z});
}

// The box less its traversal padding (a little more, against rounding): it
// then lies inside the padded cell the build tested triangles against. An
// axis that would turn inside out keeps only its middle.
Aabb without_padding(const Aabb& box, float margin) {
  Aabb inner = box.padded(-1.1f * margin);
  for (int axis = 0; axis < 3; ++axis)
    if (inner.lo[axis] > inner.hi[axis]) inner.lo[axis] = inner.hi[axis] = box.center()[axis];
  return inner;
}

bool boxes_touch(const Aabb& a, const Aabb& b) {
  return a.lo.x <= b.hi.x && a.hi.x >= b.lo.x && a.lo.y <= b.hi.y && a.hi.y >= b.lo.y &&
         a.lo.z <= b.hi.z && a.hi.z >= b.lo.z;
}

bool inside(const glm::vec3& p, const Aabb& box) {
  return glm::all(glm::lessThanEqual(box.lo, p)) && glm::all(glm::lessThanEqual(p, box.hi));
}

// Per leaf: every triangle overlapping its box (less the traversal padding,
// per triangle_overlaps_box) is in its list, and every listed one overlaps
// the box. Per triangle: it is in some leaf, and each sampled point of it
// (corners, edges, inside) lies in the box of a leaf that lists it, which is
// what traversal needs to find it there (ChildrenInsideParent does the rest).
TEST(Octree, EveryOverlappedTriangleReachable) {
  for (const TreeCase& test_case : tree_cases()) {
    SCOPED_TRACE(test_case.name);
    const Scene& scene = *test_case.scene;
    const OctreeBvh tree(scene, test_case.settings);
    const float margin = traversal_margin(tree, scene);
    std::vector<Aabb> triangle_bounds(scene.triangle_count());
    for (uint32_t id = 0; id < scene.triangle_count(); ++id)
      for (int corner = 0; corner < 3; ++corner)
        triangle_bounds[id].extend(scene.vertex(id, corner));

    std::vector<std::vector<uint32_t>> leaves_of(scene.triangle_count());
    int missing = 0;
    for (uint32_t n = 0; n < tree.nodes().size(); ++n) {
      const Node& node = tree.nodes()[n];
      if (!node.is_leaf) continue;
      const auto first = tree.leaf_triangles().begin() + node.first;
      const std::set<uint32_t> listed(first, first + node.count);
      EXPECT_EQ(listed.size(), size_t(node.count)) << "leaf " << n << " lists a triangle twice";
      for (uint32_t id : listed) {
        leaves_of.at(id).push_back(n);
        EXPECT_TRUE(triangle_overlaps_box(scene.vertex(id, 0), scene.vertex(id, 1),
                                          scene.vertex(id, 2), node.box))
            << "leaf " << n << " lists triangle " << id << ", which misses its box";
      }
      const Aabb cell_part = without_padding(node.box, margin);
      for (uint32_t id = 0; id < scene.triangle_count(); ++id) {
        if (!boxes_touch(triangle_bounds[id], cell_part) || listed.count(id)) continue;
        if (!triangle_overlaps_box(scene.vertex(id, 0), scene.vertex(id, 1), scene.vertex(id, 2),
                                   cell_part))
          continue;
        if (++missing <= 5)
          ADD_FAILURE() << "triangle " << id << " overlaps leaf " << n << " (depth " << node.depth
                        << ") but is not in its list";
      }
    }
    EXPECT_EQ(missing, 0);

    constexpr int kSteps = 6;
    int unreachable = 0;
    for (uint32_t id = 0; id < scene.triangle_count(); ++id) {
      ASSERT_FALSE(leaves_of[id].empty()) << "triangle " << id << " is in no leaf";
      const glm::vec3 a = scene.vertex(id, 0), b = scene.vertex(id, 1), c = scene.vertex(id, 2);
      for (int i = 0; i <= kSteps; ++i)
        for (int j = 0; i + j <= kSteps; ++j) {
          const glm::vec3 p = a + (float(i) / kSteps) * (b - a) + (float(j) / kSteps) * (c - a);
          bool found = false;
          for (uint32_t n : leaves_of[id]) found = found || inside(p, tree.nodes()[n].box);
          if (!found && ++unreachable <= 5)
            ADD_FAILURE() << "point (" << i << "/" << kSteps << ", " << j << "/" << kSteps
                          << ") of triangle " << id << " is in no box of a leaf listing it";
        }
    }
    EXPECT_EQ(unreachable, 0);
  }
}

TEST(Octree, DepthLimitRespected) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  for (int limit = 0; limit <= 8; ++limit) {
    SCOPED_TRACE("depth limit " + std::to_string(limit));
    const OctreeBvh tree(*scene, octree_settings(limit));
    const AccelStats stats = tree.stats();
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
  for (const TreeCase& test_case : tree_cases()) {
    SCOPED_TRACE(test_case.name);
    const OctreeBvh tree(*test_case.scene, test_case.settings);
    const std::vector<Node>& nodes = tree.nodes();
    ASSERT_FALSE(nodes.empty());
    // Every cell at depth d has its root's edges halved d times.
    const float root_edge = largest_edge(test_case.scene->bounds());
    const float tiny = root_edge * test_case.settings.min_box_fraction;
    const int limit = tree.stats().depth_limit;
    // A tree that met its size budget (SizeBudgetBoundsDeepTrees) stops
    // early by design; it must stay within it.
    const size_t used = tree.stats().nodes + tree.stats().triangle_references;
    const size_t budget = kOctreeBudgetPerTriangle * (test_case.scene->triangle_count() + 1);
    ASSERT_LE(used, budget);
    if (used > budget / 2) continue;
    for (size_t i = 0; i < nodes.size(); ++i) {
      const Node& node = nodes[i];
      if (!node.is_leaf || node.count <= uint32_t(test_case.settings.max_leaf_triangles)) continue;
      const float cell_edge = std::ldexp(root_edge, -int(node.depth));
      EXPECT_TRUE(int(node.depth) == limit || cell_edge < tiny * 1.01f)
          << "leaf " << i << " holds " << node.count << " triangles at depth " << node.depth
          << " (limit " << limit << ") in a cell of edge " << cell_edge << " (tiny: " << tiny
          << ")";
    }
    EXPECT_LE(tree.stats().max_leaf_triangles, test_case.scene->triangle_count());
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
  // Each setting changes where the parallel tasks stop and how deep they go.
  struct Setting {
    int bvh_depth;
    int parallel_task_depth;
  };
  const Setting settings[] = {{-1, 2}, {-1, 1}, {3, 3}, {7, 2}};
  for (const Setting& setting : settings) {
    OctreeSettings octree = octree_settings(setting.bvh_depth);
    octree.parallel_task_depth = setting.parallel_task_depth;
    const OctreeBvh sequential(*scene, octree);
    octree.build = BuildMode::parallel;
    for (int run = 0; run < 50; ++run) {
      const OctreeBvh parallel(*scene, octree);
      ASSERT_TRUE(parallel.same_tree(sequential))
          << "run " << run << ", bvh_depth " << setting.bvh_depth << ", parallel_task_depth "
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
      corners.insert(corners.end(),
                     {p, p + glm::vec3(0.2f, 0.0f, 0.0f), p + glm::vec3(0.0f, 0.2f, 0.0f)});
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
                      {0.01f * float(x - 20), 0.013f * float(y - 20), -1.0f},
                      0.0f,
                      kInfinity};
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
  std::vector<glm::vec3> corners{
      {-3.0f, -3.0f, -2.0f}, {-2.5f, -3.0f, -2.0f}, {-3.0f, -2.5f, -2.0f}};
  const glm::vec3 a(-1.0f, -1.0f, 0.0f), b(1.0f, -1.0f, 0.0f), c(0.0f, 1.0f, 0.0f);
  corners.insert(corners.end(), {a, b, c, a, b, c});
  for (int k = 0; k < 40; ++k) {
    const glm::vec3 p(float(k % 8) * 0.7f - 3.0f, float(k / 8) * 0.7f - 3.0f, -1.0f);
    corners.insert(corners.end(),
                   {p, p + glm::vec3(0.3f, 0.0f, 0.0f), p + glm::vec3(0.0f, 0.3f, 0.0f)});
  }
  const Scene scene = make_triangle_scene(corners, "coplanar twins");
  std::vector<std::unique_ptr<Accel>> structures;
  for (const AccelKind& kind : accel_kinds())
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

// Pathological input (STYLE.md point 6): many copies of one triangle, or
// degenerate triangles collapsed to one point, as broken exports contain. No
// split can separate copies, so the tree must not keep splitting them and
// hold every copy in each of thousands of leaves. (Meshes need about 6
// references per triangle: default.obj 5.9, CornellBox-Water 5.4.)
TEST(Octree, DuplicateTrianglesStayBounded) {
  struct Case {
    const char* name;
    glm::vec3 a, b, c;
  };
  const glm::vec3 point(1.0f, 2.0f, 3.0f);
  const Case cases[] = {
      {"256 copies of one triangle", {0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}},
      {"256 triangles collapsed to one point", point, point, point}};
  for (const Case& test_case : cases) {
    SCOPED_TRACE(test_case.name);
    std::vector<glm::vec3> corners;
    for (int copy = 0; copy < 256; ++copy)
      corners.insert(corners.end(), {test_case.a, test_case.b, test_case.c});
    const Scene scene = make_triangle_scene(corners, test_case.name);
    const OctreeBvh tree(scene, OctreeSettings{});
    const AccelStats stats = tree.stats();
    EXPECT_LE(stats.triangle_references, 16 * scene.triangle_count())
        << stats.leaves << " leaves at depth " << stats.depth << " (limit " << stats.depth_limit
        << ") hold " << stats.triangle_references << " references to " << scene.triangle_count()
        << " triangles";
  }
}

// Deep trees with leaves of one triangle outgrow any scene (default.obj at
// depth 16 grew to 36 M nodes and references without the budget): the size
// budget stops them, the sequential and parallel builds still agree, and every
// hit is still flat's.
TEST(Octree, SizeBudgetBoundsDeepTrees) {
  const auto scene = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  const size_t budget = kOctreeBudgetPerTriangle * (scene->triangle_count() + 1);
  OctreeSettings settings = octree_settings(kMaxOctreeDepth, 1);
  const OctreeBvh tree(*scene, settings);
  const AccelStats stats = tree.stats();
  EXPECT_LE(stats.nodes + stats.triangle_references, budget);
  EXPECT_GT(stats.nodes + stats.triangle_references, budget / 2)
      << "this tree should use most of its budget, or the test checks nothing";
  settings.build = BuildMode::parallel;
  EXPECT_TRUE(tree.same_tree(OctreeBvh(*scene, settings)));
  const FlatTriangles flat(*scene);
  const glm::vec3 centre = scene->bounds().center();
  for (int i = 0; i < 2000; ++i) {
    const float a = 0.01f * float(i), b = 0.0137f * float(i);
    const glm::vec3 origin = centre + 3.0f * glm::vec3(std::cos(a) * std::sin(b), std::cos(b),
                                                       std::sin(a) * std::sin(b));
    const Ray ray{origin, centre - origin + 0.1f * glm::vec3(std::sin(b), 0.0f, std::cos(a)), 0.0f,
                  kInfinity};
    TraversalCounters counters;
    const Hit want = flat.closest_hit(ray, counters);
    const Hit got = tree.closest_hit(ray, counters);
    ASSERT_EQ(got.triangle, want.triangle) << "ray " << i;
    ASSERT_EQ(got.t, want.t) << "ray " << i;
  }
}

}  // namespace
}  // namespace tracer
