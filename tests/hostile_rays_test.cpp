// Every structure against rays that are not finite: a NaN compares false with
// every box plane, so a traversal that reads "not rejected" as "hit" visits
// every node (the octree read out of bounds, the wide BVH overflowed its
// stack, Embree asserted). Whatever reaches a structure, it must return
// (a hit or not) without a crash or a sanitizer report. The shader refuses
// such rays before they get here; this holds the structures to it anyway.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

std::vector<Ray> hostile_rays() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float huge = std::numeric_limits<float>::max();
  const float tiny = std::numeric_limits<float>::denorm_min();
  const glm::vec3 inside(0.0f, 1.0f, 0.0f);
  std::vector<Ray> rays;
  for (const glm::vec3& d :
       {glm::vec3(nan, 0, -1), glm::vec3(nan), glm::vec3(inf, 0, -1), glm::vec3(-inf, inf, 0),
        glm::vec3(0.0f), glm::vec3(-0.0f, 0, 0), glm::vec3(huge, huge, huge),
        glm::vec3(tiny, tiny, -tiny), glm::vec3(0, 0, -1)})
    for (const glm::vec3& o : {inside, glm::vec3(nan, 1, 3), glm::vec3(0, inf, 3),
                               glm::vec3(huge, 0, 0), glm::vec3(0, 1, 3)}) {
      Ray ray;
      ray.origin = o;
      ray.direction = d;
      rays.push_back(ray);
      ray.t_max = nan;  // shadow rays bounded by a NaN distance
      rays.push_back(ray);
    }
  return rays;
}

TEST(HostileRays, EveryStructureReturnsForNaNAndInfiniteRays) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const std::vector<Ray> rays = hostile_rays();
  for (const AccelKind& kind : accel_kinds()) {
    SCOPED_TRACE(kind.name);
    RenderSettings settings;
    const std::unique_ptr<Accel> accel = kind.build(*scene, settings);
    TraversalCounters counters;
    for (const Ray& ray : rays) {
      const Hit hit = accel->closest_hit(ray, counters);
      if (hit.found()) {
        EXPECT_LT(hit.triangle, scene->triangle_count());
      }
      accel->occluded(ray, counters);
    }
    for (size_t first = 0; first < rays.size(); first += RayPacket::kSize) {
      RayPacket packet;
      for (; packet.count < RayPacket::kSize && first + size_t(packet.count) < rays.size();
           ++packet.count)
        packet.rays[packet.count] = rays[first + size_t(packet.count)];
      Hit hits[RayPacket::kSize];
      accel->closest_hit_packet(packet, hits, counters);
      for (int i = 0; i < packet.count; ++i)
        if (hits[i].found()) {
          EXPECT_LT(hits[i].triangle, scene->triangle_count());
        }
      // A shadow packet answers as its rays do alone.
      const uint32_t occluded = accel->occluded_packet(packet, counters);
      for (int i = 0; i < packet.count; ++i)
        EXPECT_EQ(bool(occluded >> i & 1u), accel->occluded(packet.rays[i], counters))
            << "lane " << i;
    }
  }
}

}  // namespace
}  // namespace tracer
