#pragma once
// The one ray-triangle test of tracelab: Moller & Trumbore, "Fast, Minimum
// Storage Ray/Triangle Intersection", JGT 1997. Every accel structure
// calls this function with the same (v0, e1 = v1 - v0, e2 = v2 - v0), so every
// stage computes the same t, u and v for the same ray, bit for bit.
#include <cmath>
#include <glm/geometric.hpp>

#include "tracer/geometry/ray.h"

namespace tracer {

struct TriangleHit {
  float t;
  float u;
  float v;
};

// True when the ray meets the triangle at some t > ray.t_min (the caller
// decides whether t is near enough). Degenerate (zero-area) and NaN triangles
// never hit: every comparison with NaN is false.
inline bool intersect_triangle(const Ray& ray, const glm::vec3& v0, const glm::vec3& e1,
                               const glm::vec3& e2, TriangleHit& out) {
  const glm::vec3 p = glm::cross(ray.direction, e2);
  const float det = glm::dot(e1, p);
  if (!(std::abs(det) > 0.0f)) return false;  // parallel, degenerate or NaN
  const float inv_det = 1.0f / det;
  const glm::vec3 s = ray.origin - v0;
  const float u = glm::dot(s, p) * inv_det;
  if (!(u >= 0.0f && u <= 1.0f)) return false;
  const glm::vec3 q = glm::cross(s, e1);
  const float v = glm::dot(ray.direction, q) * inv_det;
  if (!(v >= 0.0f && u + v <= 1.0f)) return false;
  const float t = glm::dot(e2, q) * inv_det;
  if (!(t > ray.t_min) || !std::isfinite(t)) return false;
  out = {t, u, v};
  return true;
}

}  // namespace tracer
