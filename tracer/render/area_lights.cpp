#include "tracer/render/area_lights.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace tracer {
namespace {

float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

}  // namespace

AreaLights::AreaLights(const Scene& scene) : scene_(scene) {
  double total = 0.0;
  std::vector<double> weights;
  for (uint32_t id = 0; id < scene.triangles.size(); ++id) {
    const TriangleIndices& tri = scene.triangles[id];
    const Material& material = scene.materials[tri.material];
    if (!material.is_emissive()) continue;
    const glm::vec3 p0 = scene.positions[tri.vertex[0]];
    const float area = 0.5f * glm::length(glm::cross(scene.positions[tri.vertex[1]] - p0,
                                                     scene.positions[tri.vertex[2]] - p0));
    const double weight = double(area) * double(luminance(material.emission));
    if (!(weight > 0.0)) continue;  // zero-area or black-body emitters add nothing
    triangles_.push_back(id);
    areas_.push_back(area);
    total += weight;
    weights.push_back(total);
  }
  total_weight_ = float(total);
  for (double w : weights) cumulative_.push_back(float(w / total));
  if (!cumulative_.empty()) cumulative_.back() = 1.0f;
}

LightSample AreaLights::sample(float u0, float u1, float u2) const {
  const size_t i =
      size_t(std::upper_bound(cumulative_.begin(), cumulative_.end(), u0) - cumulative_.begin());
  const size_t k = std::min(i, triangles_.size() - 1);
  const float probability = cumulative_[k] - (k == 0 ? 0.0f : cumulative_[k - 1]);
  const uint32_t id = triangles_[k];
  const TriangleIndices& tri = scene_.triangles[id];
  const glm::vec3 p0 = scene_.positions[tri.vertex[0]];
  const glm::vec3 e1 = scene_.positions[tri.vertex[1]] - p0;
  const glm::vec3 e2 = scene_.positions[tri.vertex[2]] - p0;
  // Uniform on the triangle: the square root warps the unit square onto it.
  const float r = std::sqrt(u1);
  LightSample s;
  s.position = p0 + (r * (1.0f - u2)) * e1 + (r * u2) * e2;
  s.normal = glm::normalize(glm::cross(e1, e2));
  s.emission = scene_.materials[tri.material].emission;
  s.pdf_area = probability / areas_[k];
  s.triangle = id;
  return s;
}

}  // namespace tracer
