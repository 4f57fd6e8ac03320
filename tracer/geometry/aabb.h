#pragma once
// Axis-aligned bounding box and the slab test against a ray.
#include <cmath>
#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "tracer/geometry/ray.h"

namespace tracer {

struct Aabb {
  glm::vec3 lo{kInfinity};
  glm::vec3 hi{-kInfinity};

  void extend(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const Aabb& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  glm::vec3 extent() const { return empty() ? glm::vec3(0.0f) : hi - lo; }
  glm::vec3 center() const { return 0.5f * (lo + hi); }
  // Grown by `margin` on every side; keeps flat boxes (a single quad) from
  // having zero width, which the slab test would handle badly.
  Aabb padded(float margin) const { return {lo - glm::vec3(margin), hi + glm::vec3(margin)}; }
  bool contains(const Aabb& b) const {
    return lo.x <= b.lo.x && lo.y <= b.lo.y && lo.z <= b.lo.z && hi.x >= b.hi.x && hi.y >= b.hi.y &&
           hi.z >= b.hi.z;
  }
  bool operator==(const Aabb&) const = default;
};

// Per-ray constants for the slab test.
struct RayBoxQuery {
  glm::vec3 origin;
  glm::vec3 inv_direction;  // +-inf for a zero or -0.0 component
  bool negative[3];         // sign of inv_direction, so -0.0 counts as negative
  int sign_octant = 0;      // bit i set when negative[i]: picks an octree's visiting order

  explicit RayBoxQuery(const Ray& ray) : origin(ray.origin), inv_direction(1.0f / ray.direction) {
    for (int axis = 0; axis < 3; ++axis) {
      negative[axis] = std::signbit(inv_direction[axis]);
      sign_octant |= negative[axis] ? 1 << axis : 0;
    }
  }
};

// Slab test (Kay & Kajiya 1986; Williams et al., "An Efficient and Robust
// Ray-Box Intersection Algorithm", JGT 2005). Near and far planes are chosen by
// the sign of the direction, not by comparing distances, so a ray parallel to
// a slab that starts exactly on its plane gives 0 * inf = NaN only where the
// comparisons below ignore it (NaN never narrows the interval). Writes the
// entry distance, clipped to [t_min, t_max].
inline bool intersect_box(const Aabb& box, const RayBoxQuery& q, float t_min, float t_max,
                          float& t_entry) {
  for (int axis = 0; axis < 3; ++axis) {
    const float near_plane = q.negative[axis] ? box.hi[axis] : box.lo[axis];
    const float far_plane = q.negative[axis] ? box.lo[axis] : box.hi[axis];
    const float t_near = (near_plane - q.origin[axis]) * q.inv_direction[axis];
    const float t_far = (far_plane - q.origin[axis]) * q.inv_direction[axis];
    if (t_near > t_min) t_min = t_near;
    if (t_far < t_max) t_max = t_far;
  }
  t_entry = t_min;
  return t_min <= t_max;
}

}  // namespace tracer
