#pragma once
// The largest |coordinate| anything may have: scene vertices, the camera,
// lights. Ray-triangle tests multiply three differences of coordinates
// (Moller-Trumbore's t is a dot product of a cross product), so (2e12)^3
// must stay below float's 3.4e38; beyond it a ray's arithmetic overflows to
// infinity and NaN. Loaders and flags refuse what lies beyond, naming it.
#include <cmath>
#include <glm/vec3.hpp>

namespace tracer {

inline constexpr float kMaxCoordinate = 1e12f;

// The largest |coordinate| of the points outside the scene: the eye, the
// target and the lights. Four times the scene's, so the default view of any
// scene that loads (its eye about 1.3 extents from the centre) is inside,
// while a difference of a view point and a vertex stays within 5e12:
// (5e12)^2 * 2e12 * 3 terms = 1.5e38, below float's 3.4e38.
inline constexpr float kMaxViewCoordinate = 4e12f;

// True when every coordinate of p is within +-kMaxViewCoordinate (false for NaN).
inline bool within_view_range(const glm::vec3& p) {
  return std::fabs(p.x) <= kMaxViewCoordinate && std::fabs(p.y) <= kMaxViewCoordinate &&
         std::fabs(p.z) <= kMaxViewCoordinate;
}

// The smallest extent a scene may have: a ray-triangle determinant is a
// product of two edge lengths, and below about 1e-19 each it underflows to 0
// (every ray misses); 1e-12 keeps a margin for the products around it.
inline constexpr float kMinSceneExtent = 1e-12f;

}  // namespace tracer
