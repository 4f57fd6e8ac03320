// Exact copies of a triangle (distinct_triangles.h): the trees and Embree
// leave them out, which must change no hit. A million copies of one
// triangle cost the octree seconds of build for one leaf before.
#include "tracer/scene/distinct_triangles.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

TEST(DistinctTriangles, KeepsTheFirstOfEachExactCopy) {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0, 0, 1);
  const Scene scene = make_triangle_scene(
      {
          a,
          b,
          c,  // 0
          a,
          b,
          d,  // 1
          a,
          b,
          c,  // 2: copy of 0
          b,
          c,
          a,  // 3: 0's corners in another order: other arithmetic
          glm::vec3(-0.0f, 0, 0),
          b,
          c,  // 4: -0 is another bit pattern
          a,
          b,
          d,  // 5: copy of 1
          a,
          b,
          c,  // 6: copy of 0
      },
      "copies");
  EXPECT_EQ(distinct_triangles(scene), (std::vector<uint32_t>{0, 1, 3, 4}));
  EXPECT_TRUE(distinct_triangles(make_triangle_scene({}, "empty")).empty());
}

TEST(DistinctTriangles, CopiesChangeNoHitInAnyStructure) {
  // default.obj with every triangle twice over, the copies after all the
  // originals and again interleaved: the lower id must win every tie.
  const auto original = tests::load_scene(tests::scene_path("default.obj"));
  std::vector<glm::vec3> corners;
  for (int round = 0; round < 2; ++round)
    for (uint32_t id = 0; id < original->triangle_count(); ++id)
      for (int copy = 0; copy < 1 + round; ++copy)
        for (int corner = 0; corner < 3; ++corner) corners.push_back(original->vertex(id, corner));
  const Scene scene = make_triangle_scene(corners, "default.obj, copied");
  const size_t distinct = original->triangle_count();
  ASSERT_EQ(distinct_triangles(scene).size(), distinct);

  RenderSettings settings;
  const std::unique_ptr<Accel> flat = find_accel("flat")->build(scene, settings);
  const Aabb box = scene.bounds();
  std::vector<Ray> rays;
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j) {
      Ray ray;
      ray.origin = box.center() + glm::vec3(0.0f, 0.0f, 3.0f * box.extent().z + 1.0f);
      const glm::vec3 target =
          box.lo + box.extent() * glm::vec3((i + 0.5f) / 24, (j + 0.5f) / 24, 0.5f);
      ray.direction = target - ray.origin;
      ray.t_max = 0.9f;
      rays.push_back(ray);
    }
  for (const AccelKind& kind : accel_kinds()) {
    if (!kind.exact) continue;
    SCOPED_TRACE(kind.name);
    const std::unique_ptr<Accel> accel = kind.build(scene, settings);
    TraversalCounters counters;
    int hits = 0;
    for (const Ray& ray : rays) {
      const Hit want = flat->closest_hit(ray, counters);
      const Hit got = accel->closest_hit(ray, counters);
      EXPECT_EQ(got.triangle, want.triangle);
      EXPECT_EQ(got.t, want.t);
      if (got.found()) {
        EXPECT_LT(got.triangle, distinct) << "a copy won a tie";
      }
      EXPECT_EQ(accel->occluded(ray, counters), flat->occluded(ray, counters));
      hits += want.found() ? 1 : 0;
    }
    EXPECT_GT(hits, 100);
    if (kind.uses_tree_settings) {
      EXPECT_LE(accel->stats().triangle_references,
                kind.name == std::string("octree") ? 64 * distinct : distinct)
          << "the copies are in the tree";
    }
  }
}

TEST(DistinctTriangles, AMillionCopiesBuildOneSmallLeaf) {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  std::vector<glm::vec3> corners;
  corners.reserve(3'000'000);
  for (int i = 0; i < 1'000'000; ++i) corners.insert(corners.end(), {a, b, c});
  const Scene scene = make_triangle_scene(corners, "a million copies");
  RenderSettings settings;
  for (const char* name : {"octree", "sah", "wide"}) {
    SCOPED_TRACE(name);
    const AccelStats stats = find_accel(name)->build(scene, settings)->stats();
    EXPECT_EQ(stats.triangle_references, 1u);
  }
}

}  // namespace
}  // namespace tracer
