#pragma once
// A UV sphere of a chosen triangle count: the scene that grows a structure to
// a million triangles with no file (the SAH build benchmark, and the bench's
// growth table, which puts one inside CornellBox-Water).
#include <cstddef>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "tracer/scene/scene.h"

namespace tracer {

struct SphereSettings {
  size_t triangles = 1000000;          // about: 4 rings^2 - 4 rings (generated_sphere.cpp)
  glm::vec3 center{0.0f, 0.5f, 0.0f};  // scene units
  float radius = 0.3f;                 // scene units
};

// Its corners, three per triangle, ring by ring from the top pole.
std::vector<glm::vec3> generated_sphere_corners(const SphereSettings& sphere);
// The sphere alone: one shape, the default material.
Scene generated_sphere_scene(const SphereSettings& sphere);
// `base` with the sphere appended as one more shape of a default grey
// diffuse material: base's triangles keep their ids, the sphere's follow.
Scene with_generated_sphere(const Scene& base, const SphereSettings& sphere);

}  // namespace tracer
