// Camera::primary_packet, the frame's primary rays 8 at a time in AVX lanes,
// against primary_ray, its scalar definition: the same rays bit for bit for
// every block shape a frame's edge leaves (1 to 4 columns, 1 or 2 rows), on
// cameras from narrow to wide and at odd image sizes.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>

#include "tracer/geometry/camera.h"

namespace tracer {
namespace {

bool same_bits(float a, float b) {
  return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b);
}

bool same_ray(const Ray& a, const Ray& b) {
  for (int axis = 0; axis < 3; ++axis)
    if (!same_bits(a.origin[axis], b.origin[axis]) ||
        !same_bits(a.direction[axis], b.direction[axis]))
      return false;
  return same_bits(a.t_min, b.t_min) && same_bits(a.t_max, b.t_max);
}

TEST(CameraPacket, PacketRaysAreThePrimaryRaysBitForBit) {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> coordinate(-50.0f, 50.0f);
  int compared = 0;
  for (const float fov : {kMinFovDegrees, 1.0f, 45.0f, 120.0f, kMaxFovDegrees}) {
    CameraSettings settings;
    settings.eye = {coordinate(random), coordinate(random), coordinate(random)};
    settings.target = {coordinate(random), coordinate(random), coordinate(random)};
    settings.vertical_fov_degrees = fov;
    const int width = 37, height = 23;
    const Camera camera(settings, width, height);
    for (int y = 0; y < height; y += 2)
      for (int x = 0; x < width; x += 4)
        for (int columns = 1; columns <= 4; ++columns)
          for (int rows = 1; rows <= 2; ++rows) {
            RayPacket packet;
            camera.primary_packet(x, y, columns, rows, packet);
            ASSERT_EQ(packet.count, columns * rows);
            for (int lane = 0; lane < packet.count; ++lane) {
              const Ray expected = camera.primary_ray(x + lane % columns, y + lane / columns);
              ASSERT_TRUE(same_ray(packet.rays[lane], expected))
                  << "fov " << fov << ", block at " << x << "," << y << " of " << columns << "x"
                  << rows << ", lane " << lane;
              ++compared;
            }
          }
  }
  const int blocks = 12 * 10;                            // of each camera, per shape
  const int rays_per_shape = (1 + 2 + 3 + 4) * (1 + 2);  // columns x rows, summed
  EXPECT_EQ(compared, 5 * blocks * rays_per_shape);
}

}  // namespace
}  // namespace tracer
