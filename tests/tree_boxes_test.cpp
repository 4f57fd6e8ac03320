// The boxes a tree structure lists for the inspector and the viewer's
// overlay (tracer/accel/tree_boxes.h), and the boxes a ray visited: every
// leaf's box holds its triangles, the depths follow the parents, the depth
// range filters, and a ray's visited boxes start at the root and account for
// exactly the boxes and triangles its traversal counted.
#include "tracer/accel/tree_boxes.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <memory>
#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/triangle_box_overlap.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

constexpr const char* kTrees[] = {"octree", "sah", "wide"};

std::unique_ptr<Accel> build(const Scene& scene, const char* name, RenderSettings settings = {}) {
  settings.accel = name;
  return find_accel(name)->build(scene, settings);
}

// Primary rays over a coarse grid of the default view, and from each hit
// point a shadow ray to the light above the scene's middle.
struct TestRays {
  std::vector<Ray> closest, shadow;
};
TestRays test_rays(const Scene& scene) {
  TestRays rays;
  const Aabb bounds = scene.bounds();
  const Camera camera(frame_bounds(bounds, 45.0f, 4.0f / 3.0f), 64, 48);
  const std::unique_ptr<Accel> flat = build(scene, "flat");
  const glm::vec3 light = bounds.center() + glm::vec3(0.0f, 0.45f * bounds.extent().y, 0.0f);
  for (int y = 0; y < 48; y += 3)
    for (int x = 0; x < 64; x += 3) {
      const Ray ray = camera.primary_ray(x, y);
      rays.closest.push_back(ray);
      TraversalCounters unused;
      const Hit hit = flat->closest_hit(ray, unused);
      if (!hit.found()) continue;
      Ray shadow;
      shadow.origin = ray.origin + ray.direction * hit.t * 0.999f;
      shadow.direction = light - shadow.origin;
      shadow.t_min = 1e-4f;
      shadow.t_max = 1.0f;
      rays.shadow.push_back(shadow);
    }
  return rays;
}

TEST(TreeBoxes, EveryLeafsBoxHoldsItsTrianglesAndDepthsFollowTheParents) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  for (const char* name : kTrees) {
    const std::unique_ptr<Accel> accel = build(*scene, name);
    const TreeBoxes tree = accel->tree_boxes();
    ASSERT_FALSE(tree.boxes.empty()) << name;
    EXPECT_EQ(tree.boxes[0].parent, kNoParentBox) << name;
    EXPECT_EQ(tree.boxes[0].depth, 0) << name;
    EXPECT_EQ(tree.max_depth(), accel->stats().depth) << name;
    size_t leaves = 0, references = 0;
    for (size_t i = 0; i < tree.boxes.size(); ++i) {
      const TreeBox& b = tree.boxes[i];
      if (i > 0) {
        ASSERT_LT(b.parent, i) << name << ": a parent is listed before its children";
        EXPECT_EQ(b.depth, tree.boxes[b.parent].depth + 1) << name << ", box " << i;
        EXPECT_TRUE(tree.boxes[b.parent].box.contains(b.box)) << name << ", box " << i;
        EXPECT_FALSE(tree.boxes[b.parent].is_leaf()) << name << ", box " << i;
      }
      if (!b.is_leaf()) continue;
      ++leaves;
      references += b.triangle_count;
      ASSERT_LE(size_t(b.first_triangle) + b.triangle_count, tree.leaf_triangles.size());
      for (uint32_t k = 0; k < b.triangle_count; ++k) {
        const uint32_t id = tree.leaf_triangles[b.first_triangle + k];
        const glm::vec3 v0 = scene->vertex(id, 0), v1 = scene->vertex(id, 1),
                        v2 = scene->vertex(id, 2);
        if (std::string(name) == "octree") {
          // A cell holds the triangles that overlap it, clipped to them.
          EXPECT_TRUE(triangle_overlaps_box(v0, v1, v2, b.box)) << name << ", leaf " << i;
        } else {
          Aabb bounds;
          for (const glm::vec3& v : {v0, v1, v2}) bounds.extend(v);
          EXPECT_TRUE(b.box.contains(bounds)) << name << ", leaf " << i << ", triangle " << id;
        }
      }
    }
    EXPECT_EQ(leaves, accel->stats().leaves) << name;
    EXPECT_EQ(references, accel->stats().triangle_references) << name;
  }
}

TEST(TreeBoxes, DepthRangeKeepsExactlyThoseDepths) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  for (const char* name : kTrees) {
    const TreeBoxes tree = build(*scene, name)->tree_boxes();
    ASSERT_GE(tree.max_depth(), 2) << name;
    const std::vector<uint32_t> picked = tree.in_depth_range(1, 2);
    size_t expected = 0;
    for (const TreeBox& b : tree.boxes) expected += b.depth >= 1 && b.depth <= 2;
    EXPECT_EQ(picked.size(), expected) << name;
    for (uint32_t i : picked) {
      EXPECT_GE(tree.boxes[i].depth, 1) << name;
      EXPECT_LE(tree.boxes[i].depth, 2) << name;
    }
    EXPECT_EQ(tree.in_depth_range(0, 0), std::vector<uint32_t>{0}) << name << ": the root alone";
    EXPECT_EQ(tree.in_depth_range(0, tree.max_depth()).size(), tree.boxes.size()) << name;
    EXPECT_TRUE(tree.in_depth_range(tree.max_depth() + 1, tree.max_depth() + 5).empty()) << name;
  }
}

// What one traversal visited, checked against its own counters.
void expect_visits_account_for_counters(const char* name, const TreeBoxes& tree,
                                        const VisitedBoxes& visited,
                                        const TraversalCounters& counters, size_t ray) {
  if (counters.boxes_tested == 0) {
    EXPECT_TRUE(visited.empty());
    return;
  }
  uint64_t triangles = 0;
  std::vector<bool> seen(tree.boxes.size(), false);
  for (size_t k = 0; k < visited.size(); ++k) {
    const uint32_t i = visited[k];
    ASSERT_LT(i, tree.boxes.size()) << name << ", ray " << ray;
    if (k == 0) {
      EXPECT_EQ(i, 0u) << name << ", ray " << ray << ": the root comes first";
    }
    if (k > 0) {
      EXPECT_TRUE(seen[tree.boxes[i].parent])
          << name << ", ray " << ray << ": box " << i << " before its parent";
    }
    EXPECT_FALSE(seen[i]) << name << ", ray " << ray << ": box " << i << " visited twice";
    seen[i] = true;
    triangles += tree.boxes[i].triangle_count;
  }
  EXPECT_EQ(triangles, counters.triangles_tested)
      << name << ", ray " << ray << ": the visited leaves hold every triangle it tested";
}

TEST(TreeBoxes, VisitingTraversalsAnswerBitForBitAndStartAtTheRoot) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const TestRays rays = test_rays(*scene);
  ASSERT_GT(rays.shadow.size(), 20u);
  for (const char* name : kTrees) {
    const std::unique_ptr<Accel> accel = build(*scene, name);
    const TreeBoxes tree = accel->tree_boxes();
    size_t visited_rays = 0;
    for (size_t r = 0; r < rays.closest.size(); ++r) {
      TraversalCounters plain, visiting;
      VisitedBoxes visited;
      const Hit a = accel->closest_hit(rays.closest[r], plain);
      const Hit b = accel->closest_hit_visiting(rays.closest[r], visiting, visited);
      EXPECT_EQ(a.triangle, b.triangle) << name << ", ray " << r;
      EXPECT_EQ(a.t, b.t) << name << ", ray " << r;
      EXPECT_EQ(plain.boxes_tested, visiting.boxes_tested) << name << ", ray " << r;
      EXPECT_EQ(plain.triangles_tested, visiting.triangles_tested) << name << ", ray " << r;
      expect_visits_account_for_counters(name, tree, visited, visiting, r);
      visited_rays += !visited.empty();
      if (a.found()) {
        bool in_visited_leaf = false;
        for (uint32_t i : visited)
          for (uint32_t k = 0; k < tree.boxes[i].triangle_count; ++k)
            in_visited_leaf |= tree.leaf_triangles[tree.boxes[i].first_triangle + k] == a.triangle;
        EXPECT_TRUE(in_visited_leaf) << name << ", ray " << r << ": the hit's leaf was visited";
      }
    }
    EXPECT_GT(visited_rays, rays.closest.size() / 2) << name;
    for (size_t r = 0; r < rays.shadow.size(); ++r) {
      TraversalCounters plain, visiting;
      VisitedBoxes visited;
      EXPECT_EQ(accel->occluded(rays.shadow[r], plain),
                accel->occluded_visiting(rays.shadow[r], visiting, visited))
          << name << ", shadow ray " << r;
      EXPECT_EQ(plain.boxes_tested, visiting.boxes_tested) << name << ", shadow ray " << r;
      expect_visits_account_for_counters(name, tree, visited, visiting, r);
    }
  }
}

TEST(TreeBoxes, StructuresWithoutATreeListNoBoxes) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const TestRays rays = test_rays(*scene);
  for (const char* name : {"flat", "nested"}) {
    const std::unique_ptr<Accel> accel = build(*scene, name);
    EXPECT_TRUE(accel->tree_boxes().boxes.empty()) << name;
    TraversalCounters counters;
    VisitedBoxes visited;
    accel->closest_hit_visiting(rays.closest[rays.closest.size() / 2], counters, visited);
    EXPECT_TRUE(visited.empty()) << name;
  }
}

// The overlay draws with world_to_clip: a point on a pixel's primary ray must
// land on that pixel.
TEST(Camera, WorldToClipIsTheInverseOfPrimaryRays) {
  CameraSettings settings;
  settings.eye = {0.3f, 1.1f, 3.2f};
  settings.target = {-0.2f, 0.8f, 0.0f};
  settings.vertical_fov_degrees = 50.0f;
  const int width = 320, height = 200;
  const Camera camera(settings, width, height);
  const glm::mat4 m = camera.world_to_clip(0.01f);
  for (const auto& [px, py] : {std::pair{0.5f, 0.5f}, {160.0f, 100.0f}, {319.5f, 13.25f}}) {
    const Ray ray = camera.primary_ray_through(px, py);
    for (float t : {0.5f, 2.0f, 40.0f}) {
      const glm::vec4 clip = m * glm::vec4(ray.origin + t * ray.direction, 1.0f);
      ASSERT_GT(clip.w, 0.0f);
      EXPECT_NEAR((clip.x / clip.w + 1.0f) * 0.5f * width, px, 1e-3f * width);
      EXPECT_NEAR((1.0f - clip.y / clip.w) * 0.5f * height, py, 1e-3f * height);
      EXPECT_GT(clip.z, -clip.w) << "in front of the near plane";
      EXPECT_LT(clip.z, clip.w);
    }
  }
  // Behind the eye: outside the clip volume.
  const Ray ray = camera.primary_ray(10, 10);
  const glm::vec4 behind = m * glm::vec4(ray.origin - 1.0f * ray.direction, 1.0f);
  EXPECT_LT(behind.z, -behind.w);
}

}  // namespace
}  // namespace tracer
