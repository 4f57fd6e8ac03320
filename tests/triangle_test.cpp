// The one ray-triangle test (triangle_intersect.h, Moller-Trumbore): where it
// hits, and the named robustness cases: degenerate and NaN triangles, rays in
// the triangle's plane, edges shared by a closed mesh, re-intersection.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <memory>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/accel/flat_triangles.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/triangle_intersect.h"
#include "tracer/geometry/watertight_intersect.h"
#include "tracer/render/renderer.h"

namespace tracer {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The test's own corners: v0, v1, v2 (the edges are formed as every structure does).
bool intersect(const Ray& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
               TriangleHit& hit) {
  return intersect_triangle(ray, v0, v1 - v0, v2 - v0, hit);
}

const glm::vec3 kV0{0.0f, 0.0f, 0.0f}, kV1{1.0f, 0.0f, 0.0f}, kV2{0.0f, 1.0f, 0.0f};

TEST(Triangle, HitsAtExpectedDistanceAndBarycentrics) {
  TriangleHit hit{};
  ASSERT_TRUE(intersect({{0.25f, 0.5f, 2.0f}, {0.0f, 0.0f, -1.0f}}, kV0, kV1, kV2, hit));
  EXPECT_EQ(hit.t, 2.0f);
  EXPECT_EQ(hit.u, 0.25f);  // weight of v1
  EXPECT_EQ(hit.v, 0.5f);   // weight of v2
  // An unnormalised direction measures t in its own length.
  ASSERT_TRUE(intersect({{0.25f, 0.5f, 2.0f}, {0.0f, 0.0f, -4.0f}}, kV0, kV1, kV2, hit));
  EXPECT_EQ(hit.t, 0.5f);
  // Two-sided: from behind as well.
  ASSERT_TRUE(intersect({{0.25f, 0.25f, -3.0f}, {0.0f, 0.0f, 1.0f}}, kV0, kV1, kV2, hit));
  EXPECT_EQ(hit.t, 3.0f);
  EXPECT_EQ(hit.u, 0.25f);
  EXPECT_EQ(hit.v, 0.25f);
}

TEST(Triangle, EdgesAndCornersAreInside) {
  TriangleHit hit{};
  const glm::vec3 down{0.0f, 0.0f, -1.0f};
  for (const glm::vec3& p : {kV0, kV1, kV2, glm::vec3(0.5f, 0.0f, 0.0f),
                             glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0.5f, 0.5f, 0.0f)}) {
    EXPECT_TRUE(intersect({p + glm::vec3(0.0f, 0.0f, 1.0f), down}, kV0, kV1, kV2, hit))
        << p.x << " " << p.y;
    EXPECT_EQ(hit.t, 1.0f);
  }
  EXPECT_FALSE(intersect({{0.5f, 0.5001f, 1.0f}, down}, kV0, kV1, kV2, hit));
  EXPECT_FALSE(intersect({{-0.0001f, 0.5f, 1.0f}, down}, kV0, kV1, kV2, hit));
}

TEST(Triangle, MissesBehindOriginAndAtTMin) {
  TriangleHit hit{};
  EXPECT_FALSE(intersect({{0.25f, 0.25f, 2.0f}, {0.0f, 0.0f, 1.0f}}, kV0, kV1, kV2, hit));
  Ray ray{{0.25f, 0.25f, 2.0f}, {0.0f, 0.0f, -1.0f}, 2.0f, kInfinity};
  EXPECT_FALSE(intersect(ray, kV0, kV1, kV2, hit)) << "t == t_min is excluded";
  ray.t_min = std::nextafter(2.0f, 0.0f);
  EXPECT_TRUE(intersect(ray, kV0, kV1, kV2, hit));
}

TEST(Triangle, DegenerateNeverHits) {
  struct Case {
    const char* name;
    glm::vec3 v0, v1, v2;
  };
  const Case cases[] = {
      {"all corners equal", {0.2f, 0.2f, 0.0f}, {0.2f, 0.2f, 0.0f}, {0.2f, 0.2f, 0.0f}},
      {"collinear", {0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {0.5f, 0.5f, 0.0f}},
      {"two corners equal", {0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}},
      {"NaN corner", {0.0f, 0.0f, 0.0f}, {kNaN, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}},
      {"all NaN", {kNaN, kNaN, kNaN}, {kNaN, kNaN, kNaN}, {kNaN, kNaN, kNaN}},
      {"infinite corner", {0.0f, 0.0f, 0.0f}, {kInfinity, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}},
  };
  for (const Case& c : cases) {
    for (const Ray& ray : {Ray{{0.2f, 0.2f, 1.0f}, {0.0f, 0.0f, -1.0f}},
                           Ray{{0.5f, 0.5f, 1.0f}, {0.0f, 0.0f, -1.0f}},
                           Ray{{0.1f, 0.1f, 1.0f}, {0.1f, 0.2f, -1.0f}}}) {
      TriangleHit hit{-1.0f, -1.0f, -1.0f};
      EXPECT_FALSE(intersect(ray, c.v0, c.v1, c.v2, hit)) << c.name;
      EXPECT_EQ(hit.t, -1.0f) << c.name << ": the output is left alone on a miss";
    }
  }
  // A NaN ray cannot hit a good triangle either.
  TriangleHit hit{};
  EXPECT_FALSE(intersect({{0.2f, 0.2f, 1.0f}, {kNaN, 0.0f, -1.0f}}, kV0, kV1, kV2, hit));
  EXPECT_FALSE(intersect({{kNaN, 0.2f, 1.0f}, {0.0f, 0.0f, -1.0f}}, kV0, kV1, kV2, hit));
}

TEST(Triangle, ParallelRayMisses) {
  TriangleHit hit{};
  // In the triangle's plane, through its interior.
  EXPECT_FALSE(intersect({{-1.0f, 0.25f, 0.0f}, {1.0f, 0.0f, 0.0f}}, kV0, kV1, kV2, hit));
  // Parallel to the plane, above it.
  EXPECT_FALSE(intersect({{-1.0f, 0.25f, 0.5f}, {1.0f, 0.0f, 0.0f}}, kV0, kV1, kV2, hit));
  EXPECT_FALSE(intersect({{-1.0f, 0.25f, 0.5f}, {1.0f, -0.0f, 0.0f}}, kV0, kV1, kV2, hit));
}

// Rays from the centre of a closed mesh aimed exactly at its shared corners and
// edge midpoints, where a test that is not watertight lets a ray through a
// crack. Through the flat structure with each intersector: Moller-Trumbore
// lets some through (576 of sphere.obj's 7680; every stage shares it, so
// parity holds, and --intersector watertight is the cure), the watertight
// test none.
int rays_escaping_closed_mesh(Intersector intersector, int& aimed) {
  const auto scene = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  const FlatTriangles flat(*scene, intersector);
  int escaped = 0;
  aimed = 0;
  for (uint32_t id = 0; id < scene->triangle_count(); ++id) {
    const glm::vec3 a = scene->vertex(id, 0), b = scene->vertex(id, 1), c = scene->vertex(id, 2);
    for (const glm::vec3& target : {a, b, c, 0.5f * (a + b), 0.5f * (b + c), 0.5f * (c + a)}) {
      ++aimed;
      TraversalCounters counters;
      const Ray ray{{0.0f, 0.0f, 0.0f}, target};
      if (!flat.closest_hit(ray, counters).found()) ++escaped;
    }
  }
  return escaped;
}

TEST(Triangle, ClosedMeshCracksLetMollerTrumboreRaysThroughNotWatertightOnes) {
  int aimed = 0;
  EXPECT_GT(rays_escaping_closed_mesh(Intersector::moller_trumbore, aimed), 0)
      << "Moller-Trumbore became watertight here: the watertight option's reason is gone";
  EXPECT_EQ(aimed, 7680);
  EXPECT_EQ(rays_escaping_closed_mesh(Intersector::watertight, aimed), 0) << "of " << aimed;
}

TEST(Triangle, WatertightTestHasNoCracksInAClosedMesh) {
  const auto scene = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  int escaped = 0, aimed = 0;
  for (uint32_t id = 0; id < scene->triangle_count(); ++id) {
    const glm::vec3 a = scene->vertex(id, 0), b = scene->vertex(id, 1), c = scene->vertex(id, 2);
    for (const glm::vec3& target : {a, b, c, 0.5f * (a + b), 0.5f * (b + c), 0.5f * (c + a)}) {
      ++aimed;
      const ShearedRay ray(Ray{{0.0f, 0.0f, 0.0f}, target});
      bool hit = false;
      for (uint32_t j = 0; j < scene->triangle_count() && !hit; ++j) {
        TriangleHit h;
        hit = intersect_triangle_watertight(ray, scene->vertex(j, 0), scene->vertex(j, 1),
                                            scene->vertex(j, 2), h);
      }
      if (!hit && ++escaped <= 5)
        ADD_FAILURE() << std::hexfloat << "ray towards (" << target.x << ", " << target.y << ", "
                      << target.z << ") escaped near triangle " << id;
    }
  }
  EXPECT_EQ(escaped, 0) << "of " << aimed << " rays";
}

// The watertight test finds the same hits as Moller-Trumbore away from edges.
TEST(Triangle, WatertightAgreesWithMollerTrumboreInside) {
  const glm::vec3 v0(0, 0, 0), v1(1, 0, 0), v2(0, 1, 0);
  const Ray ray{{0.25f, 0.25f, 1.0f}, {0.0f, 0.0f, -1.0f}};
  TriangleHit mt{}, wt{};
  ASSERT_TRUE(intersect_triangle(ray, v0, v1 - v0, v2 - v0, mt));
  ASSERT_TRUE(intersect_triangle_watertight(ShearedRay(ray), v0, v1, v2, wt));
  EXPECT_FLOAT_EQ(wt.t, mt.t);
  EXPECT_FLOAT_EQ(wt.u, mt.u);
  EXPECT_FLOAT_EQ(wt.v, mt.v);
  TriangleHit miss{};
  EXPECT_FALSE(intersect_triangle_watertight(
      ShearedRay(Ray{{2.0f, 2.0f, 1.0f}, {0.0f, 0.0f, -1.0f}}), v0, v1, v2, miss));
  EXPECT_FALSE(intersect_triangle_watertight(
      ShearedRay(Ray{{0.2f, 0.2f, 1.0f}, {0.0f, 0.0f, 0.0f}}), v0, v1, v2, miss));
}

// A secondary ray leaves a surface from the hit point pushed out by the
// shader's ray_offset; it must not find its own triangle again ("shadow acne").
TEST(Triangle, ReintersectFromOffsetHitPointMissesItself) {
  const auto scene = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  const FlatTriangles flat(*scene);
  Renderer renderer(scene);
  RenderSettings settings;
  settings.width = 32;
  settings.height = 24;
  const float offset = renderer.shading_for(settings).ray_offset;
  const Camera camera(renderer.camera_for(settings), settings.width, settings.height);
  int hits = 0;
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x) {
      TraversalCounters counters;
      const Ray primary = camera.primary_ray(x, y);
      const Hit hit = flat.closest_hit(primary, counters);
      if (!hit.found()) continue;
      ++hits;
      const glm::vec3 p0 = scene->vertex(hit.triangle, 0);
      const glm::vec3 e1 = scene->vertex(hit.triangle, 1) - p0;
      const glm::vec3 e2 = scene->vertex(hit.triangle, 2) - p0;
      const glm::vec3 point = p0 + hit.u * e1 + hit.v * e2;
      glm::vec3 normal = glm::normalize(glm::cross(e1, e2));
      if (glm::dot(normal, primary.direction) > 0.0f) normal = -normal;
      const glm::vec3 d = glm::normalize(primary.direction);
      const Ray reflected{point + offset * normal, d - 2.0f * glm::dot(d, normal) * normal};
      const Hit again = flat.closest_hit(reflected, counters);
      EXPECT_NE(again.triangle, hit.triangle) << "pixel (" << x << ", " << y << ")";
      EXPECT_FALSE(again.found()) << "pixel (" << x << ", " << y
                                  << "): a convex mesh cannot be hit again from outside";
    }
  EXPECT_GT(hits, 100);
}

}  // namespace
}  // namespace tracer
