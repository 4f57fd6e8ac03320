#pragma once
// Normalising a vector whose squared length leaves float's range. glm's
// normalize squares the components: a triangle 1e10 across has a cross
// product of 1e20, whose square overflows to infinity (its normal becomes 0),
// and one 1e-20 across underflows to 0 (its normal becomes NaN). Both then
// send NaN rays into a structure. In range, this is glm's normalize, bit for
// bit; out of range, the vector is first scaled by its largest component.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace tracer {

// `fallback` when v is zero or not finite.
inline glm::vec3 unit_vector(const glm::vec3& v, const glm::vec3& fallback) {
  const float squared = glm::dot(v, v);
  if (squared > 1e-30f && squared < 1e30f) return glm::normalize(v);
  const float largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  if (!(largest > 0.0f) || !std::isfinite(largest)) return fallback;
  return glm::normalize(v / largest);
}

inline bool is_finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace tracer
