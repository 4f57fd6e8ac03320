#pragma once
// Where a secondary ray starts, off the surface it leaves, against
// self-intersection ("shadow acne") and light leaks:
//   epsilon: a fixed distance along the normal, 1e-4 of the scene's size
//            (the report's way; wrong for scenes far from unit size or far
//            from the origin);
//   robust:  Wächter and Binder, "A Fast and Robust Method for Avoiding
//            Self-Intersection" (Ray Tracing Gems, ch. 6, 2019): a few units
//            in the last place of each coordinate, so the offset scales with
//            the point's magnitude, with a small fixed step near the origin.
//            The paper's two constants for "near the origin" (1/32 and
//            1/65536) assume a scene of about unit size; here they are
//            scaled by the scene's size, or a scene 1e-4 across would be
//            pushed 7% of its size off every surface (the stability
//            bench's scale scenario found it).
#include <bit>
#include <cmath>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>

#include "tracer/base/name_table.h"

namespace tracer {

enum class OffsetMethod { epsilon, robust };

// --offset, the panel's offset row and the stats' "offset".
inline std::span<const NamedValue<OffsetMethod>> offset_methods() {
  static constexpr NamedValue<OffsetMethod> kRows[] = {
      {OffsetMethod::epsilon, "epsilon",
       "a fixed step along the normal, 1e-4 of the scene's size: the report's way"},
      {OffsetMethod::robust, "robust",
       "a few ulps of each coordinate: Wächter and Binder, Ray Tracing Gems ch. 6"},
  };
  return kRows;
}

inline const char* offset_method_name(OffsetMethod method) {
  return name_of(offset_methods(), method);
}

// n: unit geometric normal on the side the ray leaves towards; scene_size:
// the scene's extent (or distance from the origin, if larger).
inline glm::vec3 robust_offset(const glm::vec3& p, const glm::vec3& n, float scene_size = 1.0f) {
  const float near_origin = scene_size / 32.0f;  // below this, ulps are too small to help
  const float float_step = scene_size / 65536.0f;
  constexpr float kUlpsPerUnit = 256.0f;
  glm::vec3 out;
  for (int axis = 0; axis < 3; ++axis) {
    const int32_t ulps = int32_t(kUlpsPerUnit * n[axis]);
    const int32_t bits = std::bit_cast<int32_t>(p[axis]);
    const float moved = std::bit_cast<float>(bits + (p[axis] < 0.0f ? -ulps : ulps));
    out[axis] = std::fabs(p[axis]) < near_origin ? p[axis] + float_step * n[axis] : moved;
  }
  return out;
}

// epsilon: the epsilon method's distance, 1e-4 of scene_size.
inline glm::vec3 offset_origin(OffsetMethod method, const glm::vec3& p, const glm::vec3& n,
                               float epsilon, float scene_size) {
  return method == OffsetMethod::robust ? robust_offset(p, n, scene_size) : p + epsilon * n;
}

}  // namespace tracer
