#pragma once
// A ray and the closest hit found along it.
#include <bit>
#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>

namespace tracer {

inline constexpr float kInfinity = std::numeric_limits<float>::infinity();
inline constexpr uint32_t kNoTriangle = std::numeric_limits<uint32_t>::max();

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // need not be normalised
  float t_min = 0.0f;                      // hits at t <= t_min are ignored
  float t_max = kInfinity;                 // shadow rays: the distance to the light
};

// Whether a ray may enter a structure: a finite origin and direction. A NaN
// compares false with every box plane, so each structure returns "no hit"
// for any other ray before it traverses (fail closed), whatever sent it.
inline bool is_traceable(const Ray& ray) {
  const float sum = ray.origin.x + ray.origin.y + ray.origin.z + ray.direction.x + ray.direction.y +
                    ray.direction.z;
  return sum - sum == 0.0f;  // NaN or +-inf in any term makes this false
}

struct Hit {
  float t = kInfinity;
  uint32_t triangle = kNoTriangle;  // the triangle's id: its order in the OBJ file
  float u = 0.0f;                   // barycentrics of vertex 1 and vertex 2
  float v = 0.0f;
  bool found() const { return triangle != kNoTriangle; }
};

// The one total order every stage uses to pick a hit: nearer first, and among
// equal distances the lower triangle id. It makes the result independent of
// the order in which an accel structure visits triangles.
inline bool is_closer(float t, uint32_t triangle, const Hit& best) {
  return t < best.t || (t == best.t && triangle < best.triangle);
}

// The same hit bit for bit (triangle, t, u and v): what every exact stage
// must give, whatever its structure and scheduler.
inline bool same_bits(const Hit& a, const Hit& b) {
  return a.triangle == b.triangle && std::bit_cast<uint32_t>(a.t) == std::bit_cast<uint32_t>(b.t) &&
         std::bit_cast<uint32_t>(a.u) == std::bit_cast<uint32_t>(b.u) &&
         std::bit_cast<uint32_t>(a.v) == std::bit_cast<uint32_t>(b.v);
}

// What a traversal did, for the heat map and the bench.
struct TraversalCounters {
  uint64_t boxes_tested = 0;
  uint64_t triangles_tested = 0;
};

}  // namespace tracer
