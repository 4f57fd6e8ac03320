#include "tracer/scene/generated_sphere.h"

#include <algorithm>
#include <cmath>

#include "tracer/scene/material.h"

namespace tracer {

std::vector<glm::vec3> generated_sphere_corners(const SphereSettings& sphere) {
  // rings x 2 rings quads, two triangles each, less the quads' second
  // triangle at the poles, where it would have two corners on the pole:
  // 4 rings^2 - 4 rings triangles. The poles are exact points (sin(pi) in
  // float is not 0, which left slivers a few 1e-8 wide there, whose
  // Moller-Trumbore "hits" landed outside their own bounding boxes).
  const int rings = std::max(2, int(std::lround(std::sqrt(double(sphere.triangles) / 4.0))));
  const float pi = 3.14159265f;
  const auto point = [&](int ring, int segment) {
    if (ring == 0) return sphere.center + glm::vec3(0.0f, sphere.radius, 0.0f);
    if (ring == rings) return sphere.center - glm::vec3(0.0f, sphere.radius, 0.0f);
    const float theta = pi * float(ring) / float(rings);
    const float phi = 2.0f * pi * float(segment) / float(2 * rings);
    return sphere.center + sphere.radius * glm::vec3(std::sin(theta) * std::cos(phi),
                                                     std::cos(theta),
                                                     std::sin(theta) * std::sin(phi));
  };
  std::vector<glm::vec3> corners;
  corners.reserve(size_t(rings) * size_t(2 * rings) * 6);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < 2 * rings; ++j) {
      if (i != rings - 1)  // at the bottom pole, point(i + 1, j) == point(i + 1, j + 1)
        corners.insert(corners.end(), {point(i, j), point(i + 1, j), point(i + 1, j + 1)});
      if (i != 0)  // at the top pole, point(i, j) == point(i, j + 1)
        corners.insert(corners.end(), {point(i, j), point(i + 1, j + 1), point(i, j + 1)});
    }
  return corners;
}

Scene generated_sphere_scene(const SphereSettings& sphere) {
  const std::vector<glm::vec3> corners = generated_sphere_corners(sphere);
  return make_triangle_scene(
      corners, "generated sphere, " + std::to_string(corners.size() / 3) + " triangles");
}

Scene with_generated_sphere(const Scene& base, const SphereSettings& sphere) {
  const std::vector<glm::vec3> corners = generated_sphere_corners(sphere);
  Scene scene = base;
  scene.source =
      base.source + " + generated sphere, " + std::to_string(corners.size() / 3) + " triangles";
  const uint32_t material = uint32_t(scene.materials.size());
  scene.materials.push_back(default_material());
  const uint32_t shape = uint32_t(scene.shapes.size());
  scene.shapes.push_back(Shape{"generated sphere", material, {}});
  const uint32_t first_position = uint32_t(scene.positions.size());
  scene.positions.insert(scene.positions.end(), corners.begin(), corners.end());
  scene.triangles.reserve(scene.triangles.size() + corners.size() / 3);
  scene.shapes.back().triangles.reserve(corners.size() / 3);
  for (uint32_t i = 0; i < corners.size() / 3; ++i) {
    const uint32_t v = first_position + 3 * i;
    scene.shapes.back().triangles.push_back(uint32_t(scene.triangles.size()));
    scene.triangles.push_back(
        {{v, v + 1, v + 2}, {kNoNormal, kNoNormal, kNoNormal}, material, shape});
  }
  return scene;
}

}  // namespace tracer
