#pragma once
// Reproducible uniform samples for the synthetic ray and triangle sets. The
// output of std::mt19937 is fixed by the standard, but the std distributions
// are not, so the conversion to float is done here: every machine times the
// same inputs.
#include <cstdint>
#include <glm/vec3.hpp>
#include <random>

namespace tracelab::bench {

class RandomSamples {
 public:
  explicit RandomSamples(uint32_t seed) : engine_(seed) {}

  // Uniform in [lo, hi): the top 24 bits, exactly representable as a float.
  float uniform(float lo, float hi) { return lo + (hi - lo) * (float(engine_() >> 8) * 0x1p-24f); }
  // Uniform in the box [lo, hi). One statement per axis: the order in which
  // function arguments are evaluated is unspecified.
  glm::vec3 uniform(const glm::vec3& lo, const glm::vec3& hi) {
    glm::vec3 p;
    p.x = uniform(lo.x, hi.x);
    p.y = uniform(lo.y, hi.y);
    p.z = uniform(lo.z, hi.z);
    return p;
  }
  bool coin() { return (engine_() >> 31) != 0; }

 private:
  std::mt19937 engine_;
};

}  // namespace tracelab::bench
