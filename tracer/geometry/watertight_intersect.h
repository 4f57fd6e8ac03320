#pragma once
// The watertight ray-triangle test of Woop, Benthin and Wald, "Watertight
// Ray/Triangle Intersection", JCGT 2(1), 2013. The ray is sheared so that it
// runs along +z through the origin; the triangle's corners are projected into
// that frame and the 2D edge functions decide the hit. An edge shared by two
// triangles gets the same edge function (same corners, same arithmetic) in
// both, so no ray can pass between them; ties at exactly zero are recomputed
// in double precision, as the paper does.
//
// It needs the three corners as stored (not v0 + e1, which rounds), and costs
// more than Moller-Trumbore (tracer/triangle_intersect.h), which stays the
// default: the stability bench measures what it buys.
#include <cmath>
#include <glm/vec3.hpp>
#include <utility>

#include "tracer/geometry/ray.h"
#include "tracer/geometry/triangle_intersect.h"

namespace tracer {

// What the test precomputes once per ray.
struct ShearedRay {
  int kx = 0, ky = 1, kz = 2;             // the axes, kz where the direction is largest
  float sx = 0.0f, sy = 0.0f, sz = 0.0f;  // the shear
  glm::vec3 origin{0.0f};
  float t_min = 0.0f;
  bool valid = false;  // false for a zero or NaN direction (and the default: hits nothing)

  ShearedRay() = default;
  explicit ShearedRay(const Ray& ray) : origin(ray.origin), t_min(ray.t_min) {
    const glm::vec3 a = glm::abs(ray.direction);
    kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (ray.direction[kz] < 0.0f) std::swap(kx, ky);  // keep the winding
    valid = a[kz] > 0.0f;
    sx = valid ? ray.direction[kx] / ray.direction[kz] : 0.0f;
    sy = valid ? ray.direction[ky] / ray.direction[kz] : 0.0f;
    sz = valid ? 1.0f / ray.direction[kz] : 0.0f;
  }
};

// True when the ray meets the triangle (v0, v1, v2) at t > ray.t_min; u and v
// weigh v1 and v2 as in intersect_triangle.
inline bool intersect_triangle_watertight(const ShearedRay& r, const glm::vec3& v0,
                                          const glm::vec3& v1, const glm::vec3& v2,
                                          TriangleHit& out) {
  if (!r.valid) return false;
  const glm::vec3 a = v0 - r.origin, b = v1 - r.origin, c = v2 - r.origin;
  const float ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
  const float bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
  const float cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];
  float u = cx * by - cy * bx;                // weighs v0
  float v = ax * cy - ay * cx;                // weighs v1
  float w = bx * ay - by * ax;                // weighs v2
  if (u == 0.0f || v == 0.0f || w == 0.0f) {  // on an edge: decide it exactly
    u = float(double(cx) * double(by) - double(cy) * double(bx));
    v = float(double(ax) * double(cy) - double(ay) * double(cx));
    w = float(double(bx) * double(ay) - double(by) * double(ax));
  }
  if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
  const float det = u + v + w;
  if (!(det != 0.0f)) return false;  // degenerate, edge-on, or NaN
  const float az = r.sz * a[r.kz], bz = r.sz * b[r.kz], cz = r.sz * c[r.kz];
  const float t_scaled = u * az + v * bz + w * cz;
  const float inv_det = 1.0f / det;
  const float t = t_scaled * inv_det;
  if (!(t > r.t_min) || !std::isfinite(t)) return false;
  out = {t, v * inv_det, w * inv_det};
  return true;
}

}  // namespace tracer
