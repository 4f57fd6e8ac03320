// The SAH BVH's invariants (sah_bvh.h, binned_sah_builder.h): 32-byte nodes,
// every triangle in exactly one leaf, children inside their parent, the leaf
// size and depth limits, a depth-first layout, and the same hits as the flat
// list on rays of every kind, including the named robustness cases.
#include "tracer/accel/sah_bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/accel/flat_triangles.h"
#include "tracer/scene/distinct_triangles.h"
#include "tracer/scene/generated_sphere.h"

namespace tracer {
namespace {

using Config = BinnedSahBuilder::Config;

Config sah_config(int bvh_depth, int max_leaf_triangles = 8) {
  Config config;
  config.bvh_depth = bvh_depth;
  config.max_leaf_triangles = max_leaf_triangles;
  return config;
}

// Many small triangles on a bumpy grid, a fan of slivers sharing a vertex,
// and copies of one triangle, which no SAH border can part.
Scene crowded_scene() {
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j) {
      const glm::vec3 p(float(i) * 0.1f, float(j) * 0.1f, 0.05f * float((i * 7 + j * 3) % 5));
      corners.insert(corners.end(),
                     {p, p + glm::vec3(0.08f, 0.0f, 0.0f), p + glm::vec3(0.0f, 0.08f, 0.02f)});
    }
  for (int k = 0; k < 40; ++k) {
    const float a = 0.02f * float(k);
    corners.insert(corners.end(), {glm::vec3(0.0f), glm::vec3(std::cos(a), std::sin(a), 0.3f),
                                   glm::vec3(std::cos(a + 0.01f), std::sin(a + 0.01f), 0.3f)});
  }
  for (int k = 0; k < 20; ++k)
    corners.insert(corners.end(), {glm::vec3(1.0f, 1.0f, 1.0f), glm::vec3(1.2f, 1.0f, 1.0f),
                                   glm::vec3(1.0f, 1.2f, 1.0f)});
  return make_triangle_scene(corners, "crowded");
}

struct TreeCase {
  std::string name;
  std::shared_ptr<const Scene> scene;
  Config config;
};

std::vector<TreeCase> tree_cases() {
  const auto default_scene = tests::load_scene(tests::scene_path("default.obj"));
  const auto sphere = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  const auto crowded = std::make_shared<const Scene>(crowded_scene());
  Config many_chunks = sah_config(-1, 4);
  many_chunks.min_chunk_triangles = 16;
  many_chunks.max_chunk_depth = 8;
  return {{"default.obj", default_scene, sah_config(-1)},
          {"default.obj leaf 1", default_scene, sah_config(-1, 1)},
          {"default.obj depth 3", default_scene, sah_config(3)},
          {"default.obj many chunks", default_scene, many_chunks},
          {"sphere.obj leaf 2", sphere, sah_config(-1, 2)},
          {"crowded leaf 4", crowded, sah_config(-1, 4)},
          {"crowded leaf 1 depth 6", crowded, sah_config(6, 1)},
          {"crowded depth 0", crowded, sah_config(0)}};
}

struct VisitedNode {
  const BvhNode* node;
  const BvhNode* parent;  // nullptr for the root
  int depth;
};

// Every node, depth first (left child first); checks no pair is reached twice.
std::vector<VisitedNode> walk(const BinaryBvh& tree) {
  std::vector<VisitedNode> nodes;
  if (tree.pairs.empty()) return nodes;
  std::vector<int> pair_visits(tree.pairs.size(), 0);
  std::vector<VisitedNode> stack{{&tree.root(), nullptr, 0}};
  pair_visits[0] = 1;
  while (!stack.empty()) {
    const VisitedNode visit = stack.back();
    stack.pop_back();
    nodes.push_back(visit);
    if (visit.node->is_leaf()) continue;
    const uint32_t pair = visit.node->first;
    EXPECT_GT(pair, 0u) << "pair 0 holds the root alone";
    EXPECT_LT(pair, tree.pairs.size());
    if (pair == 0 || pair >= tree.pairs.size()) continue;
    EXPECT_EQ(++pair_visits[pair], 1) << "pair " << pair << " has two parents";
    for (int side = 1; side >= 0; --side)
      stack.push_back({&tree.pairs[pair].child[side], visit.node, visit.depth + 1});
  }
  for (size_t p = 0; p < pair_visits.size(); ++p)
    EXPECT_EQ(pair_visits[p], 1) << "pair " << p << " is unreachable";
  return nodes;
}

TEST(SahBvh, NodesAre32BytesAndPairsFillACacheLine) {
  EXPECT_EQ(sizeof(BvhNode), 32u);
  EXPECT_EQ(sizeof(BvhNodePair), 64u);
  EXPECT_EQ(alignof(BvhNodePair), 64u);
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const SahBvh bvh(*scene, sah_config(-1));
  EXPECT_EQ(reinterpret_cast<uintptr_t>(bvh.tree().pairs.data()) % 64, 0u);
}

TEST(SahBvh, EveryTriangleInExactlyOneLeaf) {
  for (const TreeCase& test_case : tree_cases()) {
    SCOPED_TRACE(test_case.name);
    const SahBvh bvh(*test_case.scene, test_case.config);
    const BinaryBvh& tree = bvh.tree();
    // Exact copies (crowded has 20 of one triangle) are left out: distinct_triangles.h.
    const std::vector<uint32_t> distinct = distinct_triangles(*test_case.scene);
    const size_t n = distinct.size();
    ASSERT_EQ(tree.triangle_order.size(), n);
    std::vector<int> in_leaves(n, 0);
    for (const VisitedNode& visit : walk(tree)) {
      if (!visit.node->is_leaf()) continue;
      ASSERT_LE(size_t(visit.node->first) + visit.node->count, n);
      for (uint32_t i = visit.node->first; i < visit.node->first + visit.node->count; ++i)
        ++in_leaves[i];
    }
    for (size_t i = 0; i < n; ++i) ASSERT_EQ(in_leaves[i], 1) << "leaf-order slot " << i;
    std::vector<uint32_t> ids = tree.triangle_order;
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, distinct);
    EXPECT_EQ(bvh.stats().triangle_references, n);
  }
}

TEST(SahBvh, ChildBoxesInsideParentAndLeavesHoldTheirTriangles) {
  for (const TreeCase& test_case : tree_cases()) {
    SCOPED_TRACE(test_case.name);
    const SahBvh bvh(*test_case.scene, test_case.config);
    for (const VisitedNode& visit : walk(bvh.tree())) {
      if (visit.parent) {
        EXPECT_TRUE(visit.parent->box.contains(visit.node->box));
      }
      if (!visit.node->is_leaf()) continue;
      for (uint32_t i = visit.node->first; i < visit.node->first + visit.node->count; ++i) {
        const uint32_t id = bvh.tree().triangle_order[i];
        for (int corner = 0; corner < 3; ++corner) {
          Aabb point;
          point.extend(test_case.scene->vertex(id, corner));
          ASSERT_TRUE(visit.node->box.contains(point)) << "triangle " << id;
        }
      }
    }
  }
}

TEST(SahBvh, DepthAndLeafSizeLimits) {
  for (const TreeCase& test_case : tree_cases()) {
    SCOPED_TRACE(test_case.name);
    const SahBvh bvh(*test_case.scene, test_case.config);
    const int limit = BinnedSahBuilder(test_case.config).depth_limit();
    int deepest = 0;
    for (const VisitedNode& visit : walk(bvh.tree())) {
      EXPECT_LE(visit.depth, limit);
      if (!visit.node->is_leaf()) continue;
      deepest = std::max(deepest, visit.depth);
      // Only the depth limit, or triangles no border can part (the copies in
      // the crowded scene), make a leaf larger than the limit.
      if (visit.depth < limit &&
          visit.node->count > uint32_t(test_case.config.max_leaf_triangles)) {
        const uint32_t first_id = bvh.tree().triangle_order[visit.node->first];
        for (uint32_t i = visit.node->first; i < visit.node->first + visit.node->count; ++i)
          for (int corner = 0; corner < 3; ++corner)
            EXPECT_EQ(test_case.scene->vertex(bvh.tree().triangle_order[i], corner),
                      test_case.scene->vertex(first_id, corner))
                << "an oversized leaf that SAH could have split";
      }
    }
    EXPECT_EQ(bvh.tree().depth, deepest);
    EXPECT_EQ(bvh.stats().depth, deepest);
    EXPECT_EQ(bvh.stats().depth_limit, limit);
  }
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const SahBvh one_leaf(*scene, sah_config(0));
  ASSERT_EQ(one_leaf.tree().pairs.size(), 1u);
  EXPECT_TRUE(one_leaf.tree().root().is_leaf());
  EXPECT_EQ(one_leaf.tree().root().count, scene->triangle_count());
  EXPECT_EQ(one_leaf.stats().nodes, 1u);
}

// Pre-order: a node's children pair comes right after the pairs of the
// subtrees visited before it. Inside one chunk that is exactly depth first;
// chunks are joined depth first, so pairs always come after their parent's.
TEST(SahBvh, DepthFirstLayout) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Config one_chunk = sah_config(-1);
  one_chunk.min_chunk_triangles = std::numeric_limits<size_t>::max();
  const SahBvh bvh(*scene, one_chunk);
  uint32_t expected_pair = 1;
  for (const VisitedNode& visit : walk(bvh.tree()))
    if (!visit.node->is_leaf()) {
      EXPECT_EQ(visit.node->first, expected_pair++);
    }
  EXPECT_EQ(expected_pair, bvh.tree().pairs.size());

  Config chunks = sah_config(-1);
  chunks.min_chunk_triangles = 64;
  const SahBvh chunked(*scene, chunks);
  for (size_t p = 0; p < chunked.tree().pairs.size(); ++p)
    for (const BvhNode& child : chunked.tree().pairs[p].child)
      if (!child.is_leaf() && child.first != 0) {
        EXPECT_GT(child.first, p);
      }
  EXPECT_EQ(chunked.stats().nodes, bvh.stats().nodes) << "chunks change the layout, not the tree";
}

TEST(SahBvh, ChunkedBuildIsTheSameTreeInAnotherOrder) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Config one_chunk = sah_config(-1);
  one_chunk.min_chunk_triangles = std::numeric_limits<size_t>::max();
  Config chunks = sah_config(-1);
  chunks.min_chunk_triangles = 64;
  const SahBvh a(*scene, one_chunk), b(*scene, chunks);
  EXPECT_EQ(a.tree().triangle_order, b.tree().triangle_order);
  EXPECT_EQ(a.tree().depth, b.tree().depth);
}

TEST(SahBvh, BytesPerTriangle) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const SahBvh bvh(*scene, sah_config(-1));
  const AccelStats stats = bvh.stats();
  EXPECT_EQ(stats.nodes, 2 * bvh.tree().pairs.size() - 1);
  EXPECT_GT(stats.bytes, scene->triangle_count() * 40) << "v0, e1, e2 and an id per triangle";
  // Not a speed check: the structure's size, which the issue caps at 64.
  EXPECT_LE(double(stats.bytes) / double(scene->triangle_count()), 64.0);
}

// --- against the flat list --------------------------------------------------

// Random rays through the scene's box, the 6 axis directions with +0.0 and
// -0.0 in the other components, axis-aligned rays along a grid (they graze box
// faces and shared edges), and each hit point continued and sent to a corner.
std::vector<Ray> robustness_rays(const Scene& scene, const FlatTriangles& flat) {
  std::vector<Ray> rays;
  const Aabb bounds =
      scene.bounds().empty() ? Aabb{glm::vec3(-1.0f), glm::vec3(1.0f)} : scene.bounds();
  const glm::vec3 size = glm::max(bounds.extent(), glm::vec3(1e-3f));
  std::mt19937 random(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const auto inside = [&] {
    return bounds.lo + glm::vec3(unit(random), unit(random), unit(random)) * size;
  };
  for (int i = 0; i < 400; ++i) {
    const glm::vec3 from = bounds.center() + (inside() - bounds.center()) * 3.0f;
    rays.push_back({from, inside() - from, 0.0f, kInfinity});
  }
  for (float zero : {0.0f, -0.0f})
    for (int axis = 0; axis < 3; ++axis)
      for (float sign : {1.0f, -1.0f}) {
        glm::vec3 direction(zero);
        direction[axis] = sign;
        rays.push_back({bounds.center(), direction, 0.0f, kInfinity});
        for (int i = 0; i < 8; ++i)
          for (int j = 0; j < 8; ++j) {
            glm::vec3 origin = bounds.lo + size * glm::vec3(float(i) / 7.0f, float(j) / 7.0f,
                                                            float((i + j) % 8) / 7.0f);
            origin[axis] = sign > 0.0f ? bounds.lo[axis] - 1.0f : bounds.hi[axis] + 1.0f;
            rays.push_back({origin, direction, 0.0f, kInfinity});
          }
      }
  const size_t first_rays = rays.size();
  for (size_t i = 0; i < first_rays; ++i) {
    TraversalCounters counters;
    const Hit hit = flat.closest_hit(rays[i], counters);
    if (!hit.found()) continue;
    const glm::vec3 point = rays[i].origin + hit.t * rays[i].direction;
    rays.push_back({point, rays[i].direction, 0.0f, kInfinity});
    rays.push_back({point, bounds.hi - point, 0.0f, 1.0f});
  }
  return rays;
}

void expect_same_answers_as_flat(const std::string& name, const Scene& scene,
                                 const Config& config) {
  SCOPED_TRACE(name);
  const FlatTriangles flat(scene);
  const SahBvh bvh(scene, config);
  int mismatches = 0;
  for (const Ray& ray : robustness_rays(scene, flat)) {
    TraversalCounters counters;
    const Hit expected = flat.closest_hit(ray, counters);
    const Hit got = bvh.closest_hit(ray, counters);
    if (!same_bits(got, expected) && ++mismatches <= 5)
      ADD_FAILURE() << "closest hit: sah triangle " << got.triangle << " t " << got.t
                    << ", flat triangle " << expected.triangle << " t " << expected.t;
    for (float t_max : {ray.t_max, expected.t, std::nextafter(expected.t, kInfinity)}) {
      const Ray shadow{ray.origin, ray.direction, ray.t_min, t_max};
      if (bvh.occluded(shadow, counters) != flat.occluded(shadow, counters) && ++mismatches <= 5)
        ADD_FAILURE() << "occluded differs for t_max " << t_max;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(SahBvh, SameHitsAsFlat) {
  for (const TreeCase& test_case : tree_cases())
    expect_same_answers_as_flat(test_case.name, *test_case.scene, test_case.config);
}

TEST(SahBvh, EmptyScene) {
  const Scene empty = make_triangle_scene({}, "empty");
  const SahBvh bvh(empty, sah_config(-1));
  EXPECT_TRUE(bvh.tree().pairs.empty());
  EXPECT_EQ(bvh.stats().nodes, 0u);
  TraversalCounters counters;
  const Ray ray{{0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, kInfinity};
  EXPECT_FALSE(bvh.closest_hit(ray, counters).found());
  EXPECT_FALSE(bvh.occluded(ray, counters));
}

TEST(SahBvh, OneTriangle) {
  const Scene one = make_triangle_scene(
      {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}, "one triangle");
  const SahBvh bvh(one, sah_config(-1));
  ASSERT_EQ(bvh.tree().pairs.size(), 1u);
  EXPECT_TRUE(bvh.tree().root().is_leaf());
  EXPECT_EQ(bvh.stats().leaves, 1u);
  TraversalCounters counters;
  const Hit hit = bvh.closest_hit({{0.25f, 0.25f, 1.0f}, {0.0f, 0.0f, -1.0f}}, counters);
  EXPECT_EQ(hit.triangle, 0u);
  EXPECT_EQ(hit.t, 1.0f);
  expect_same_answers_as_flat("one triangle", one, sah_config(-1));
}

// A NaN or infinite corner: left out of the tree, and never hit by the flat
// list either, so the answers still agree.
TEST(SahBvh, NonFiniteTrianglesLeftOut) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<glm::vec3> corners = {
      {0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 0.5f},
      {nan, 0.0f, 0.5f},  {0.0f, 1.0f, 0.5f}, {0.0f, 0.0f, 0.2f}, {kInfinity, 0.0f, 0.2f},
      {0.0f, 1.0f, 0.2f}, {0.5f, 0.5f, 0.1f}, {1.5f, 0.5f, 0.1f}, {0.5f, 1.5f, 0.1f}};
  Scene scene;
  scene.source = "non-finite";
  scene.positions = corners;
  scene.materials.resize(1);
  scene.shapes.push_back({"all", 0, {}});
  for (uint32_t t = 0; t < 4; ++t) {
    scene.triangles.push_back(
        {{3 * t, 3 * t + 1, 3 * t + 2}, {kNoNormal, kNoNormal, kNoNormal}, 0, 0});
    scene.shapes[0].triangles.push_back(t);
  }
  const SahBvh bvh(scene, sah_config(-1, 1));
  std::vector<uint32_t> ids = bvh.tree().triangle_order;
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<uint32_t>{0, 3}));
  expect_same_answers_as_flat("non-finite", scene, sah_config(-1, 1));
}

// A dense mesh inside a few big triangles (the growth bench's sphere in its
// box): a centroid split would mix the two, so every box near the mesh would
// span the big triangles too. The shape split gives the mesh a subtree of
// its own, one of the root's two children, with all of its triangles.
TEST(SahBvh, ShapeSplitKeepsADenseMeshInItsOwnSubtree) {
  const auto box = tests::load_scene(tests::scene_path("tests/cube.obj"));
  SphereSettings sphere;
  sphere.triangles = 20000;
  sphere.center = box->bounds().center();
  sphere.radius = 0.2f * box->bounds().extent().x;
  const Scene scene = with_generated_sphere(*box, sphere);
  const uint32_t first_sphere_id = uint32_t(box->triangle_count());
  const SahBvh bvh(scene, sah_config(-1));
  const BinaryBvh& tree = bvh.tree();
  ASSERT_FALSE(tree.root().is_leaf());
  const auto ids_under = [&](const BvhNode& top) {
    std::vector<uint32_t> ids;
    std::vector<const BvhNode*> stack = {&top};
    while (!stack.empty()) {
      const BvhNode* node = stack.back();
      stack.pop_back();
      if (node->is_leaf()) {
        ids.insert(ids.end(), tree.triangle_order.begin() + node->first,
                   tree.triangle_order.begin() + node->first + node->count);
      } else {
        stack.push_back(&tree.pairs[node->first].child[0]);
        stack.push_back(&tree.pairs[node->first].child[1]);
      }
    }
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  std::vector<uint32_t> sphere_ids(scene.triangle_count() - first_sphere_id);
  for (size_t i = 0; i < sphere_ids.size(); ++i) sphere_ids[i] = first_sphere_id + uint32_t(i);
  const BvhNodePair& root_children = tree.pairs[tree.root().first];
  const bool separated = ids_under(root_children.child[0]) == sphere_ids ||
                         ids_under(root_children.child[1]) == sphere_ids;
  EXPECT_TRUE(separated);
  expect_same_answers_as_flat("cube with a dense sphere", scene, sah_config(-1));
}

}  // namespace
}  // namespace tracer
