#include "tracer/scene/automatic_view.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "tracer/geometry/triangle_intersect.h"
#include "tracer/geometry/unit_vector.h"

namespace tracer {
namespace {

struct CentreHit {
  float t = kInfinity;
  bool front = false;  // the triangle's winding faces the ray's origin
};

// Brute force over every triangle: kInteriorRays + 2 rays once per scene
// cost less than building any structure would.
CentreHit closest_hit(const Scene& scene, const glm::vec3& origin, const glm::vec3& direction) {
  const Ray ray{origin, direction, 0.0f, kInfinity};
  CentreHit closest;
  for (uint32_t id = 0; id < scene.triangles.size(); ++id) {
    const glm::vec3 v0 = scene.vertex(id, 0);
    const glm::vec3 e1 = scene.vertex(id, 1) - v0;
    const glm::vec3 e2 = scene.vertex(id, 2) - v0;
    TriangleHit hit;
    if (intersect_triangle(ray, v0, e1, e2, hit) && hit.t < closest.t)
      closest = {hit.t, glm::dot(glm::cross(e1, e2), direction) < 0.0f};
  }
  return closest;
}

}  // namespace

AutomaticView automatic_view(const Scene& scene) {
  AutomaticView view;
  view.bounds = scene.bounds();
  view.file_camera = scene.camera;
  if (view.bounds.empty()) return view;
  const float size = glm::length(view.bounds.extent());
  glm::vec3 sum(0.0f);
  size_t count = 0;
  for (uint32_t id = 0; id < scene.triangles.size(); ++id) {
    if (!scene.material_of(id).is_emissive()) continue;
    sum += (scene.vertex(id, 0) + scene.vertex(id, 1) + scene.vertex(id, 2)) / 3.0f;
    ++count;
  }
  // Just below the emitter, so the emitter's own triangles do not shadow it.
  if (count > 0) view.emitter_light = sum / float(count) - glm::vec3(0.0f, 0.01f * size, 0.0f);

  const glm::vec3 centre = view.bounds.center();
  int front_hits = 0;
  for (int i = 0; i < kInteriorRays; ++i) {
    const float angle = 2.0f * 3.14159265f * float(i) / float(kInteriorRays);
    const CentreHit hit =
        closest_hit(scene, centre, glm::vec3(std::cos(angle), 0.0f, std::sin(angle)));
    if (hit.t < kInfinity && hit.front) ++front_hits;
  }
  if (front_hits < kInteriorMinHits) return view;
  // Along the longer horizontal axis, towards the side the centre sees farther.
  const glm::vec3 extent = view.bounds.extent();
  glm::vec3 forward = extent.x >= extent.z ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
  const float ahead = closest_hit(scene, centre, forward).t;
  float back = closest_hit(scene, centre, -forward).t;
  if (ahead < back) {
    back = ahead;
    forward = -forward;
  }
  if (!(back < kInfinity)) back = 0.5f * glm::length(extent);
  view.interior = true;
  view.interior_eye = centre - 0.5f * back * forward;
  view.interior_target = centre;
  return view;
}

CameraSettings automatic_camera(const AutomaticView& view, float vertical_fov_degrees,
                                float aspect) {
  if (view.file_camera) return *view.file_camera;
  if (!view.interior) return frame_bounds(view.bounds, vertical_fov_degrees, aspect);
  CameraSettings camera;
  camera.vertical_fov_degrees = vertical_fov_degrees;
  camera.eye = view.interior_eye;
  camera.target = view.interior_target;
  return camera;
}

PointLight default_light(const AutomaticView& view, const CameraSettings& camera) {
  if (view.bounds.empty()) return {glm::vec3(0.0f, 1.0f, 0.0f), 1.0f};
  if (view.emitter_light) return {*view.emitter_light, 1.0f};
  const glm::vec3 to_target = camera.target - camera.eye;
  const glm::vec3 forward = unit_vector(to_target, glm::vec3(0.0f, 0.0f, -1.0f));
  const glm::vec3 right = unit_vector(glm::cross(forward, camera.up), glm::vec3(1.0f, 0.0f, 0.0f));
  const glm::vec3 up = glm::cross(right, forward);
  const float distance = glm::length(to_target);
  return {camera.eye + kKeyLightOffset * distance * (up - right), 1.0f};
}

}  // namespace tracer
