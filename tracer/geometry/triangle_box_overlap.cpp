#include "tracer/geometry/triangle_box_overlap.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace tracer {
namespace {

// True when the projections of the triangle and the box onto `axis` are disjoint.
bool separated_on(const glm::vec3& axis, const glm::vec3 (&v)[3], const glm::vec3& half) {
  const float p0 = glm::dot(axis, v[0]);
  const float p1 = glm::dot(axis, v[1]);
  const float p2 = glm::dot(axis, v[2]);
  const float radius =
      half.x * std::abs(axis.x) + half.y * std::abs(axis.y) + half.z * std::abs(axis.z);
  return std::min({p0, p1, p2}) > radius || std::max({p0, p1, p2}) < -radius;
}

}  // namespace

bool triangle_overlaps_box(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                           const Aabb& box) {
  const glm::vec3 center = box.center();
  const glm::vec3 half = 0.5f * (box.hi - box.lo);
  const glm::vec3 v[3] = {a - center, b - center, c - center};

  // The box's own axes: the triangle's bounds against the box.
  for (int axis = 0; axis < 3; ++axis) {
    if (std::min({v[0][axis], v[1][axis], v[2][axis]}) > half[axis]) return false;
    if (std::max({v[0][axis], v[1][axis], v[2][axis]}) < -half[axis]) return false;
  }
  // The triangle's plane.
  const glm::vec3 edges[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  const glm::vec3 normal = glm::cross(edges[0], edges[1]);
  const float plane_distance = glm::dot(normal, v[0]);
  const float plane_radius =
      half.x * std::abs(normal.x) + half.y * std::abs(normal.y) + half.z * std::abs(normal.z);
  if (std::abs(plane_distance) > plane_radius) return false;
  // The nine cross products of box axes and triangle edges. A degenerate
  // triangle gives zero axes, which separate nothing: the test stays conservative.
  const glm::vec3 box_axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const glm::vec3& edge : edges)
    for (const glm::vec3& box_axis : box_axes)
      if (separated_on(glm::cross(box_axis, edge), v, half)) return false;
  return true;
}

}  // namespace tracer
