// The slab test (aabb.h): a ray that really passes through a box must be told
// so, including axis-aligned rays with +0.0 and -0.0 components, rays that
// start on a face, and rays that run inside the plane of a face.
#include "tracer/geometry/aabb.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <glm/common.hpp>
#include <random>

namespace tracer {
namespace {

const Aabb kUnitBox{{-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}};

bool hits(const Aabb& box, const Ray& ray, float& t_entry) {
  return intersect_box(box, RayBoxQuery(ray), ray.t_min, ray.t_max, t_entry);
}
bool hits(const Aabb& box, const Ray& ray) {
  float t_entry;
  return hits(box, ray, t_entry);
}

TEST(Aabb, EmptyExtendAndPadded) {
  Aabb box;
  EXPECT_TRUE(box.empty());
  EXPECT_EQ(box.extent(), glm::vec3(0.0f));
  box.extend(glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_FALSE(box.empty()) << "a single point is a box of zero size";
  box.extend(glm::vec3(-1.0f, 0.0f, 5.0f));
  EXPECT_EQ(box.lo, glm::vec3(-1.0f, 0.0f, 3.0f));
  EXPECT_EQ(box.hi, glm::vec3(1.0f, 2.0f, 5.0f));
  EXPECT_EQ(box.center(), glm::vec3(0.0f, 1.0f, 4.0f));
  const Aabb padded = box.padded(0.5f);
  EXPECT_TRUE(padded.contains(box));
  EXPECT_FALSE(box.contains(padded));
  EXPECT_EQ(padded.extent(), glm::vec3(3.0f, 3.0f, 3.0f));
}

TEST(Aabb, AxisAlignedRays) {
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {1.0f, -1.0f}) {
      Ray ray;
      ray.origin = glm::vec3(0.25f);
      ray.origin[axis] = -5.0f * sign;
      ray.direction = glm::vec3(0.0f);
      ray.direction[axis] = sign;
      float t_entry = -1.0f;
      EXPECT_TRUE(hits(kUnitBox, ray, t_entry)) << "axis " << axis << " sign " << sign;
      EXPECT_EQ(t_entry, 4.0f);
      // Moved outside the box sideways: the zero components must not let it hit.
      ray.origin[(axis + 1) % 3] = 1.5f;
      EXPECT_FALSE(hits(kUnitBox, ray)) << "axis " << axis << " sign " << sign;
    }
}

TEST(Aabb, NegativeZeroDirection) {
  for (float zero : {0.0f, -0.0f}) {
    // Inside the box's x and y range: hits whatever the zero's sign.
    EXPECT_TRUE(hits(kUnitBox, {{0.5f, -0.5f, 5.0f}, {zero, zero, -1.0f}})) << zero;
    EXPECT_TRUE(hits(kUnitBox, {{-0.5f, 0.5f, -5.0f}, {zero, -zero, 1.0f}})) << zero;
    // Outside it on either side: misses whatever the zero's sign.
    EXPECT_FALSE(hits(kUnitBox, {{1.5f, 0.0f, 5.0f}, {zero, zero, -1.0f}})) << zero;
    EXPECT_FALSE(hits(kUnitBox, {{-1.5f, 0.0f, 5.0f}, {zero, zero, -1.0f}})) << zero;
    EXPECT_FALSE(hits(kUnitBox, {{0.0f, 1.5f, 5.0f}, {zero, zero, -1.0f}})) << zero;
    EXPECT_FALSE(hits(kUnitBox, {{0.0f, -1.5f, 5.0f}, {zero, zero, -1.0f}})) << zero;
  }
  const RayBoxQuery query({{0.0f, 0.0f, 0.0f}, {-0.0f, 0.0f, -1.0f}});
  EXPECT_TRUE(query.negative[0]) << "-0.0 counts as negative";
  EXPECT_FALSE(query.negative[1]);
  EXPECT_TRUE(query.negative[2]);
}

TEST(Aabb, RayStartingOnFace) {
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {1.0f, -1.0f}) {
      Ray ray;
      ray.origin = glm::vec3(0.3f);
      ray.origin[axis] = side;  // exactly on the face
      ray.direction = glm::vec3(0.1f, -0.2f, 0.05f);
      ray.direction[axis] = -side;  // into the box
      float t_entry = -1.0f;
      EXPECT_TRUE(hits(kUnitBox, ray, t_entry)) << "axis " << axis << " side " << side;
      EXPECT_EQ(t_entry, 0.0f);
    }
}

// A ray running inside the plane of a face, parallel to that slab: the slab
// test computes 0 * inf = NaN there, and must still report the hit.
TEST(Aabb, ParallelToSlabOnItsPlane) {
  for (int axis = 0; axis < 3; ++axis)
    for (float plane : {-1.0f, 1.0f})
      for (float zero : {0.0f, -0.0f}) {
        Ray ray;
        ray.origin = glm::vec3(0.2f);
        ray.origin[axis] = plane;
        const int along = (axis + 1) % 3;
        ray.origin[along] = -4.0f;
        ray.direction = glm::vec3(0.0f);
        ray.direction[axis] = zero;
        ray.direction[along] = 1.0f;
        float t_entry = -1.0f;
        EXPECT_TRUE(hits(kUnitBox, ray, t_entry))
            << "axis " << axis << " plane " << plane << " zero " << zero;
        EXPECT_EQ(t_entry, 3.0f);
        // The same ray starting inside the box, on the face.
        ray.origin[along] = 0.0f;
        EXPECT_TRUE(hits(kUnitBox, ray)) << "axis " << axis << " plane " << plane;
      }
}

TEST(Aabb, FlatBox) {
  const Aabb flat{{-1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}};
  EXPECT_TRUE(hits(flat, {{0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, -1.0f}}));
  EXPECT_TRUE(hits(flat, {{0.0f, 0.0f, -1.0f}, {0.1f, 0.1f, 1.0f}}));
  EXPECT_TRUE(hits(flat, {{-3.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}})) << "in its plane";
  EXPECT_FALSE(hits(flat, {{0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}}));
}

TEST(Aabb, RespectsTInterval) {
  EXPECT_FALSE(hits(kUnitBox, {{0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 1.0f}})) << "box behind";
  EXPECT_FALSE(hits(kUnitBox, {{0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, 3.9f}))
      << "box beyond t_max";
  EXPECT_TRUE(hits(kUnitBox, {{0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, 4.0f}))
      << "t_max exactly at the entry";
  float t_entry = -1.0f;
  EXPECT_TRUE(hits(kUnitBox, {{0.0f, 0.0f, 0.0f}, {0.3f, 0.2f, 1.0f}, 0.5f, kInfinity}, t_entry))
      << "origin inside";
  EXPECT_EQ(t_entry, 0.5f) << "the entry is clipped to t_min";
}

// Random rays aimed at a random point inside the box, some with axis-aligned
// directions (zero components of either sign): every one must hit.
TEST(Aabb, RaysThroughInteriorAlwaysHit) {
  std::mt19937 random(1234);
  std::uniform_real_distribution<float> unit(0.01f, 0.99f);  // off the faces
  std::uniform_real_distribution<float> far(-50.0f, 50.0f);
  const Aabb box{{-0.3f, 2.0f, -7.0f}, {0.9f, 2.5f, -1.0f}};
  for (int i = 0; i < 20000; ++i) {
    const glm::vec3 inside =
        box.lo + glm::vec3(unit(random), unit(random), unit(random)) * (box.hi - box.lo);
    Ray ray;
    ray.origin = {far(random), far(random), far(random)};
    const int aligned = i % 3;  // 0: general; 1, 2: that many zero components
    for (int axis = 0; axis < aligned; ++axis) ray.origin[(i + axis) % 3] = inside[(i + axis) % 3];
    ray.direction = inside - ray.origin;
    for (int axis = 0; axis < 3; ++axis)
      if (ray.direction[axis] == 0.0f && (i & 4)) ray.direction[axis] = -0.0f;
    ASSERT_TRUE(hits(box, ray)) << std::hexfloat << "ray " << i << " origin (" << ray.origin.x
                                << ", " << ray.origin.y << ", " << ray.origin.z << ") direction ("
                                << ray.direction.x << ", " << ray.direction.y << ", "
                                << ray.direction.z << ")";
  }
}

}  // namespace
}  // namespace tracer
