// Embree is not bit-exact (its own triangle test), so instead of parity it
// must hit the same triangle as the flat list on at least 99.99% of
// CornellBox-Water's primary rays (issue 5), and agree on occlusion about as
// often. Built only with Embree (TRACELAB_HAS_EMBREE).
#include "tracer/accel/embree_scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/accel/flat_triangles.h"
#include "tracer/geometry/camera.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

TEST(EmbreeScene, MarkedNotExact) {
  const AccelKind* embree = find_accel("embree");
  ASSERT_NE(embree, nullptr);
  EXPECT_FALSE(embree->exact);
}

TEST(EmbreeScene, EmptySceneHitsNothing) {
  const auto scene = std::make_shared<const Scene>(make_triangle_scene({}, "empty scene"));
  const EmbreeScene embree(*scene);
  TraversalCounters counters;
  EXPECT_FALSE(embree.closest_hit(Ray{}, counters).found());
  EXPECT_FALSE(embree.occluded(Ray{}, counters));
}

TEST(EmbreeScene, CornellBoxWaterPrimaryHitIdsAgreeWithFlat) {
  if (!tests::shared_scene_exists("CornellBox-Water.obj"))
    GTEST_SKIP() << "CornellBox-Water.obj not found: the shared scenes are optional";
  const auto scene = tests::load_scene(tests::shared_scene_path("CornellBox-Water.obj"));
  const FlatTriangles flat(*scene);
  const EmbreeScene embree(*scene);
  const int width = 256, height = 192;  // the report's view
  const Camera camera(
      CameraSettings{{0.0f, 0.8f, 2.9f}, {0.0f, 0.8f, 0.0f}, {0.0f, 1.0f, 0.0f}, 45.0f}, width,
      height);
  long same = 0, same_packet = 0, rays = 0;
  TraversalCounters counters;
  for (int y = 0; y < height; y += 2)
    for (int x = 0; x < width; x += 4) {
      RayPacket packet;
      for (int row = 0; row < 2; ++row)
        for (int column = 0; column < 4; ++column)
          packet.rays[packet.count++] = camera.primary_ray(x + column, y + row);
      Hit packet_hits[RayPacket::kSize];
      embree.closest_hit_packet(packet, packet_hits, counters);
      for (int i = 0; i < packet.count; ++i) {
        const uint32_t expected = flat.closest_hit(packet.rays[i], counters).triangle;
        same += embree.closest_hit(packet.rays[i], counters).triangle == expected;
        same_packet += packet_hits[i].triangle == expected;
        ++rays;
      }
    }
  const double agreement = double(same) / double(rays);
  std::printf(
      "embree: the same triangle as flat on %ld of %ld primary rays (%.4f%%), packets %ld\n", same,
      rays, 100.0 * agreement, same_packet);
  EXPECT_GE(agreement, 0.9999);
  EXPECT_GE(double(same_packet) / double(rays), 0.9999);
}

// rtcOccluded8 answers a block's shadow rays as rtcOccluded1 does each.
TEST(EmbreeScene, ShadowPacketsAnswerAsSingleRays) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const EmbreeScene embree(*scene);
  const int width = 64, height = 48;
  const Camera camera(
      CameraSettings{{0.0f, 1.0f, 3.5f}, {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 45.0f}, width,
      height);
  const glm::vec3 light(0.3f, 1.9f, 0.4f);
  long rays = 0, occluded_rays = 0;
  TraversalCounters counters;
  for (int y = 0; y < height; y += 2)
    for (int x = 0; x < width; x += 4) {
      RayPacket shadows;
      for (int row = 0; row < 2; ++row)
        for (int column = 0; column < 4; ++column) {
          const Ray primary = camera.primary_ray(x + column, y + row);
          const Hit hit = embree.closest_hit(primary, counters);
          if (!hit.found()) continue;
          const glm::vec3 point = primary.origin + 0.999f * hit.t * primary.direction;
          shadows.rays[shadows.count++] = Ray{point, light - point, 0.0f, 1.0f};
        }
      const uint32_t occluded = embree.occluded_packet(shadows, counters);
      for (int i = 0; i < shadows.count; ++i) {
        EXPECT_EQ(bool(occluded >> i & 1u), embree.occluded(shadows.rays[i], counters))
            << "pixel block " << x << "," << y << " lane " << i;
        occluded_rays += occluded >> i & 1u;
        ++rays;
      }
    }
  EXPECT_GT(rays, width * height / 2);
  EXPECT_GT(occluded_rays, 0) << "no shadow in the view: the test tests nothing";
  EXPECT_LT(occluded_rays, rays);
}

}  // namespace
}  // namespace tracer
