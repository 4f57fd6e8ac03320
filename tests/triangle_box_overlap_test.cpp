// The exact triangle/box test (triangle_box_overlap.h) the octree build uses:
// each separating axis gets a case, and a sampled check that it never says
// "apart" for a triangle with a point inside the box.
#include "tracer/geometry/triangle_box_overlap.h"

#include <gtest/gtest.h>

#include <glm/common.hpp>
#include <random>

namespace tracer {
namespace {

const Aabb kUnitBox{{-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}};

bool overlaps(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
              const Aabb& box = kUnitBox) {
  return triangle_overlaps_box(a, b, c, box);
}

TEST(TriangleBoxOverlap, TriangleInsideBox) {
  EXPECT_TRUE(overlaps({-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.2f}, {0.0f, 0.5f, -0.3f}));
  EXPECT_TRUE(overlaps({0.5f, 0.5f, 0.5f}, {5.0f, 0.0f, 0.0f}, {0.0f, 5.0f, 0.0f}))
      << "one corner inside";
}

TEST(TriangleBoxOverlap, TriangleOutsideBox) {
  EXPECT_FALSE(overlaps({1.5f, 0.0f, 0.0f}, {3.0f, 0.0f, 0.0f}, {2.0f, 1.0f, 0.0f}))
      << "beyond +x (a box axis separates)";
  EXPECT_FALSE(overlaps({-3.0f, -3.0f, 1.2f}, {3.0f, -3.0f, 1.2f}, {0.0f, 3.0f, 1.5f}))
      << "above the box, parallel to its top (the triangle's plane separates)";
}

TEST(TriangleBoxOverlap, TouchingCountsAsOverlap) {
  EXPECT_TRUE(overlaps({1.0f, 0.0f, 0.0f}, {3.0f, 0.0f, 0.0f}, {2.0f, 1.0f, 0.0f}))
      << "a corner on the +x face";
  EXPECT_TRUE(overlaps({-3.0f, -3.0f, 1.0f}, {3.0f, -3.0f, 1.0f}, {0.0f, 3.0f, 1.0f}))
      << "lying in the top face's plane";
}

TEST(TriangleBoxOverlap, EdgeCrossingOnly) {
  // No corner inside; one edge runs straight through the box, the rest leaves it.
  EXPECT_TRUE(overlaps({-3.0f, 0.2f, 0.1f}, {3.0f, 0.2f, 0.1f}, {0.0f, -40.0f, 40.0f}));
  EXPECT_TRUE(overlaps({-3.0f, -3.0f, -3.0f}, {3.0f, 3.0f, 3.0f}, {30.0f, -30.0f, 0.0f}))
      << "edge along the box's diagonal";
}

TEST(TriangleBoxOverlap, PlaneCrossingWithoutCornersInside) {
  // A big triangle whose interior cuts through the box: no corner and no edge inside.
  EXPECT_TRUE(overlaps({-10.0f, -10.0f, 0.3f}, {10.0f, -10.0f, -0.2f}, {0.0f, 10.0f, 0.1f}));
  EXPECT_TRUE(overlaps({-10.0f, 10.0f, -10.0f}, {10.0f, -10.0f, -10.0f}, {0.0f, 0.0f, 20.0f}))
      << "tilted";
}

TEST(TriangleBoxOverlap, SeparatedOnlyByEdgeAxis) {
  // Bounds overlap the box and the plane z = 0 cuts it, yet the triangle lies
  // where x + y >= 2.2 and the box where x + y <= 2: only the axis
  // cross(z, edge) separates them.
  EXPECT_FALSE(overlaps({2.2f, 0.0f, 0.0f}, {0.0f, 2.2f, 0.0f}, {2.2f, 2.2f, 0.0f}));
  // A degenerate triangle (a segment) outside the corner, likewise.
  EXPECT_FALSE(overlaps({2.5f, 0.0f, 0.0f}, {0.0f, 2.5f, 0.0f}, {0.0f, 2.5f, 0.0f}));
  // ... and the same segment through the box is kept.
  EXPECT_TRUE(overlaps({1.5f, 0.0f, 0.0f}, {0.0f, 1.5f, 0.0f}, {0.0f, 1.5f, 0.0f}));
}

// Random triangles and boxes: when a sampled point of the triangle lies inside
// the box, the test must say they overlap (it may say so more often, never less).
TEST(TriangleBoxOverlap, NeverMissesASampledPoint) {
  std::mt19937 random(99);
  std::uniform_real_distribution<float> coordinate(-2.0f, 2.0f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const auto point = [&] {
    return glm::vec3(coordinate(random), coordinate(random), coordinate(random));
  };
  int overlapping = 0;
  for (int i = 0; i < 3000; ++i) {
    const glm::vec3 a = point(), b = point(), c = point();
    const glm::vec3 centre = point();
    const glm::vec3 half(0.1f + unit(random), 0.1f + unit(random), 0.1f + unit(random));
    const Aabb box{centre - half, centre + half};
    bool sample_inside = false;
    for (int s = 0; s < 200 && !sample_inside; ++s) {
      float u = unit(random), v = unit(random);
      if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
      const glm::vec3 p = a + u * (b - a) + v * (c - a);
      sample_inside = glm::all(glm::greaterThan(p, box.lo)) && glm::all(glm::lessThan(p, box.hi));
    }
    overlapping += sample_inside;
    if (sample_inside) {
      ASSERT_TRUE(triangle_overlaps_box(a, b, c, box)) << "case " << i;
    }
  }
  EXPECT_GT(overlapping, 300) << "the random cases should often overlap";
}

}  // namespace
}  // namespace tracer
