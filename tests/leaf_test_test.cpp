// The leaf test (leaf_test.h) on each layout and with either intersector must
// give what the plain tests give on the same rays, bit for bit: the closest
// hit of a range by is_closer (ties to the lower triangle id, whatever the
// leaf order), the first occluder in leaf order, and for a packet each ray's
// own hit.
#include "tracer/accel/leaf_test.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <random>
#include <vector>

#include "tracer/accel/flat_triangles.h"
#include "tracer/accel/leaf_triangles.h"
#include "tracer/accel/nested_shapes.h"
#include "tracer/geometry/ray_packet_lanes.h"
#include "tracer/geometry/triangle_intersect.h"
#include "tracer/geometry/watertight_intersect.h"

namespace tracer {
namespace {

// Random triangles around the origin, some degenerate, and twins: ids 3 and
// 8 are the same triangle, and so are 16 and 17, 9 and 30 (in one 8-lane
// group or apart, and in either order in the leaf orders below, so only the
// tie rule picks the lower id every time).
Scene random_scene() {
  std::mt19937 random(11);
  std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f);
  const auto point = [&] {
    return glm::vec3(coordinate(random), coordinate(random), coordinate(random));
  };
  std::vector<glm::vec3> corners;
  for (int id = 0; id < 40; ++id) {
    const glm::vec3 a = point(), b = point();
    const glm::vec3 c = id % 13 == 0 ? 2.0f * b - a : point();  // degenerate: a, b, c in a line
    corners.insert(corners.end(), {a, b, c});
  }
  for (const auto& [later, earlier] : {std::pair{8, 3}, std::pair{17, 16}, std::pair{30, 9}})
    for (int corner = 0; corner < 3; ++corner)
      corners[later * 3 + corner] = corners[earlier * 3 + corner];
  return make_triangle_scene(corners, "random triangles with twins");
}

std::vector<Ray> random_rays(int count, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_real_distribution<float> distance(0.5f, 4.0f);
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    Ray ray;
    ray.origin = 3.0f * glm::vec3(unit(random), unit(random), unit(random));
    ray.direction = 0.8f * glm::vec3(unit(random), unit(random), unit(random)) - ray.origin;
    if (i % 7 == 0) ray.direction.x = 0.0f;
    if (i % 11 == 0) ray.direction.y = -0.0f;
    ray.t_max = i % 3 == 0 ? kInfinity : distance(random) / glm::length(ray.direction);
    rays.push_back(ray);
  }
  return rays;
}

// The plain test of one triangle, as the structures were written before the leaf test.
bool plain_test(const Scene& scene, Intersector intersector, const Ray& ray, uint32_t id,
                TriangleHit& h) {
  const glm::vec3 v0 = scene.vertex(id, 0), v1 = scene.vertex(id, 1), v2 = scene.vertex(id, 2);
  return intersector == Intersector::watertight
             ? intersect_triangle_watertight(ShearedRay(ray), v0, v1, v2, h)
             : intersect_triangle(ray, v0, v1 - v0, v2 - v0, h);
}

// Both answers for leaf positions [first, first + count) of `order`, by brute force.
Hit plain_closest(const Scene& scene, Intersector intersector, const Ray& ray,
                  const std::vector<uint32_t>& order, uint32_t first, uint32_t count) {
  Hit best;
  for (uint32_t i = first; i < first + count; ++i) {
    TriangleHit h;
    if (plain_test(scene, intersector, ray, order[i], h) && is_closer(h.t, order[i], best))
      best = {h.t, order[i], h.u, h.v};
  }
  return best;
}
uint32_t plain_first_occluder(const Scene& scene, Intersector intersector, const Ray& ray,
                              const std::vector<uint32_t>& order, uint32_t first, uint32_t count) {
  for (uint32_t i = first; i < first + count; ++i) {
    TriangleHit h;
    if (plain_test(scene, intersector, ray, order[i], h) && h.t < ray.t_max) return i;
  }
  return first + count;
}

// Leaf orders to try: ids in order, reversed, and shuffled.
std::vector<std::vector<uint32_t>> leaf_orders(uint32_t n) {
  std::vector<uint32_t> ids(n);
  for (uint32_t id = 0; id < n; ++id) ids[id] = id;
  std::vector<uint32_t> reversed(ids.rbegin(), ids.rend());
  std::vector<uint32_t> shuffled = ids;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(5));
  return {ids, reversed, shuffled};
}

CornerTriangles corners_in(const Scene& scene, const std::vector<uint32_t>& order) {
  CornerTriangles out;
  for (uint32_t id : order)
    out.triangles.push_back({scene.vertex(id, 0), scene.vertex(id, 1), scene.vertex(id, 2), id});
  return out;
}

template <typename Triangles>
void expect_plain_answers(const Scene& scene, const LeafTest<Triangles>& leaf_test,
                          const std::vector<Ray>& rays, int& hits, int& occluders) {
  const uint32_t n = uint32_t(scene.triangle_count());
  std::vector<uint32_t> order(n);
  for (uint32_t i = 0; i < n; ++i) order[i] = leaf_test.triangles().id(i);
  const Intersector intersector = leaf_test.intersector();
  // Ranges of every length up to past two 8-lane groups, at several offsets.
  for (uint32_t count = 1; count <= 20; ++count)
    for (uint32_t first = 0; first + count <= n; first += 7)
      for (size_t r = 0; r < rays.size(); ++r) {
        const Ray& ray = rays[r];
        const LeafRay leaf_ray = leaf_test.prepare(ray);
        Hit best;
        leaf_test.closest(leaf_ray, first, count, best);
        const Hit expected = plain_closest(scene, intersector, ray, order, first, count);
        ASSERT_TRUE(same_bits(best, expected))
            << intersector_name(intersector) << " ray " << r << " range " << first << "+" << count
            << ": triangle " << best.triangle << " vs " << expected.triangle;
        hits += best.found();
        const uint32_t occluder = leaf_test.first_occluder(leaf_ray, first, count);
        ASSERT_EQ(occluder, plain_first_occluder(scene, intersector, ray, order, first, count))
            << intersector_name(intersector) << " ray " << r << " range " << first << "+" << count;
        ASSERT_EQ(leaf_test.any(leaf_ray, first, count), occluder < first + count);
        occluders += occluder < first + count;
      }
}

TEST(LeafTest, AgreesWithThePlainTestsOnEveryLayout) {
  const Scene scene = random_scene();
  const std::vector<Ray> rays = random_rays(300, 21);
  for (const Intersector intersector : {Intersector::moller_trumbore, Intersector::watertight}) {
    int hits = 0, occluders = 0;
    for (const std::vector<uint32_t>& order : leaf_orders(uint32_t(scene.triangle_count()))) {
      expect_plain_answers(
          scene,
          LeafTest<LeafTriangles>(scene, LeafTriangles(scene, order, BuildMode::sequential),
                                  intersector),
          rays, hits, occluders);
      expect_plain_answers(scene,
                           LeafTest<CornerTriangles>(scene, corners_in(scene, order), intersector),
                           rays, hits, occluders);
    }
    expect_plain_answers(
        scene, LeafTest<FlatTriangleArrays>(scene, FlatTriangleArrays(scene), intersector), rays,
        hits, occluders);
    EXPECT_GT(hits, 1000) << intersector_name(intersector) << ": enough hits to compare";
    EXPECT_GT(occluders, 500) << intersector_name(intersector);
  }
}

// Twins at the same distance: the lower id wins though the higher comes first
// in the leaf, in the same 8-lane group or in another, and whatever the best
// hit held before (a hit from an earlier leaf at the same distance).
TEST(LeafTest, TiesGoToTheLowerTriangleId) {
  const glm::vec3 a(-1.0f, -1.0f, 0.0f), b(1.0f, -1.0f, 0.0f), c(0.0f, 1.0f, 0.0f);
  std::vector<glm::vec3> corners;
  for (int id = 0; id < 12; ++id) corners.insert(corners.end(), {a, b, c});  // 12 twins
  const Scene scene = make_triangle_scene(corners, "twelve twins");
  const std::vector<uint32_t> order{11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0};  // 0 in the second group
  const Ray ray{{0.1f, -0.2f, 2.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, kInfinity};
  for (const Intersector intersector : {Intersector::moller_trumbore, Intersector::watertight}) {
    const LeafTest<LeafTriangles> leaf_test(
        scene, LeafTriangles(scene, order, BuildMode::sequential), intersector);
    const LeafRay leaf_ray = leaf_test.prepare(ray);
    Hit best;
    leaf_test.closest(leaf_ray, 0, 12, best);
    EXPECT_EQ(best.triangle, 0u) << intersector_name(intersector);
    EXPECT_EQ(best.t, 2.0f);
    Hit from_earlier_leaf;
    leaf_test.closest(leaf_ray, 0, 3, from_earlier_leaf);  // ids 11, 10, 9
    EXPECT_EQ(from_earlier_leaf.triangle, 9u);
    leaf_test.closest(leaf_ray, 3, 9, from_earlier_leaf);  // ids 8 .. 0
    EXPECT_EQ(from_earlier_leaf.triangle, 0u);
    Hit lower_already;
    leaf_test.closest(leaf_ray, 11, 1, lower_already);  // id 0
    leaf_test.closest(leaf_ray, 0, 11, lower_already);  // 11 .. 1 at the same t
    EXPECT_EQ(lower_already.triangle, 0u) << intersector_name(intersector);

    const LeafTest<FlatTriangleArrays> flat(scene, FlatTriangleArrays(scene), intersector);
    Hit flat_best;
    flat.closest(flat.prepare(ray), 0, 12, flat_best);
    EXPECT_TRUE(same_bits(flat_best, best));
  }
}

// The watertight test needs the scene's corners: the leaf test keeps a copy
// beside a layout of edges, and none beside the nested layout, which has them.
TEST(LeafTest, CornersKeptOnlyWhereTheLayoutHasNone) {
  const Scene scene = random_scene();
  const size_t corners = scene.triangle_count() * 3 * sizeof(glm::vec3);
  const LeafTest<FlatTriangleArrays> flat(scene, FlatTriangleArrays(scene),
                                          Intersector::watertight);
  EXPECT_EQ(flat.bytes(), flat.triangles().bytes() + corners);
  const LeafTest<FlatTriangleArrays> flat_mt(scene, FlatTriangleArrays(scene),
                                             Intersector::moller_trumbore);
  EXPECT_EQ(flat_mt.bytes(), flat_mt.triangles().bytes());
  const std::vector<uint32_t> order = leaf_orders(uint32_t(scene.triangle_count()))[0];
  const LeafTest<CornerTriangles> nested(scene, corners_in(scene, order), Intersector::watertight);
  EXPECT_EQ(nested.bytes(), nested.triangles().bytes());
  EXPECT_EQ(nested.intersector(), Intersector::watertight);
}

// The wide BVH's packet form: each active ray's hit is its own single-ray
// closest(), on both of the kernel's paths (fewer rays than triangles: each
// ray alone; otherwise each triangle against all the rays); inactive rays
// keep what they had.
TEST(LeafTest, PacketAgreesWithSingleRays) {
  const Scene scene = random_scene();
  const std::vector<uint32_t> order = leaf_orders(uint32_t(scene.triangle_count()))[2];
  const LeafTest<LeafTriangles> leaf_test(scene, LeafTriangles(scene, order, BuildMode::sequential),
                                          Intersector::moller_trumbore);
  ASSERT_TRUE(leaf_test.tests_packets());
  const LeafTest<LeafTriangles> watertight(
      scene, LeafTriangles(scene, order, BuildMode::sequential), Intersector::watertight);
  EXPECT_FALSE(watertight.tests_packets()) << "the watertight test has no packet kernel";

  const std::vector<Ray> rays = random_rays(8 * 40, 33);
  int compared = 0;
  for (size_t p = 0; p + 8 <= rays.size(); p += 8) {
    RayPacket packet;
    for (int i = 0; i < 8; ++i) packet.rays[packet.count++] = rays[p + size_t(i)];
    const PacketLanes8 lanes = load_packet_lanes(packet);
    const uint32_t active = p % 16 == 0 ? 0xffu : 0x5du;  // all rays, or 5 of them
    for (const auto& [first, count] : {std::pair{0u, 2u}, {5u, 8u}, {11u, 17u}}) {
      Hit hits[8];
      PacketHits best(hits, packet.count);
      leaf_test.closest(packet, lanes.rays, active, first, count, best);
      best.store();
      for (int i = 0; i < 8; ++i) {
        Hit single;
        if (active >> i & 1)
          leaf_test.closest(leaf_test.prepare(packet.rays[i]), first, count, single);
        EXPECT_TRUE(same_bits(hits[i], single))
            << "packet " << p / 8 << " ray " << i << " range " << first << "+" << count;
        compared += single.found();
      }
    }
  }
  EXPECT_GT(compared, 50);
}

}  // namespace
}  // namespace tracer
