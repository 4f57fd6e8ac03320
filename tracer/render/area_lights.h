#pragma once
// The scene's emissive triangles (Ke) as area lights, for soft shadows
// (--light-samples). A sample picks a triangle with probability proportional
// to its area times its emitted luminance, then a uniform point on it, so
// the estimator's variance follows where the light comes from.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "tracer/scene/scene.h"

namespace tracer {

struct LightSample {
  glm::vec3 position;
  glm::vec3 normal;    // unit, of the emitting triangle (it emits on both sides)
  glm::vec3 emission;  // Ke
  float pdf_area;      // density of this point per unit area, over all lights
  uint32_t triangle;
};

class AreaLights {
 public:
  explicit AreaLights(const Scene& scene);
  bool empty() const { return triangles_.empty(); }
  size_t size() const { return triangles_.size(); }
  // u0 picks the triangle, (u1, u2) the point; all in [0, 1).
  LightSample sample(float u0, float u1, float u2) const;

 private:
  const Scene& scene_;
  std::vector<uint32_t> triangles_;
  std::vector<float> cumulative_;  // normalised CDF of area x luminance
  std::vector<float> areas_;
  float total_weight_ = 0.0f;
};

}  // namespace tracer
