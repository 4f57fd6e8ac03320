#include "app/viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace tracelab {
namespace {

constexpr float kClosestToPole = 0.02f;  // radians kept between the view and the up axis

struct Frame {
  glm::vec3 forward, right, up;
};

Frame view_frame(const tracer::CameraSettings& c) {
  const glm::vec3 forward = glm::normalize(c.target - c.eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
  return {forward, right, glm::cross(right, forward)};
}

}  // namespace

void orbit(tracer::CameraSettings& c, float yaw, float pitch) {
  const glm::vec3 up = glm::normalize(c.up);
  glm::vec3 offset = c.eye - c.target;
  const float distance = glm::length(offset);
  if (distance <= 0.0f) return;
  // Keep the angle between the offset and up inside (pole, pi - pole).
  const float angle = std::acos(std::clamp(glm::dot(offset / distance, up), -1.0f, 1.0f));
  pitch = std::clamp(pitch, kClosestToPole - angle, float(M_PI) - kClosestToPole - angle);
  const glm::vec3 right = view_frame(c).right;
  offset = glm::angleAxis(-yaw, up) * (glm::angleAxis(pitch, right) * offset);
  c.eye = c.target + offset;
}

void pan(tracer::CameraSettings& c, float dx, float dy) {
  const Frame f = view_frame(c);
  const float distance = glm::length(c.target - c.eye);
  const float view_height = 2.0f * distance * std::tan(glm::radians(c.vertical_fov_degrees) * 0.5f);
  const glm::vec3 shift = (-dx * f.right + dy * f.up) * view_height;
  c.eye += shift;
  c.target += shift;
}

void zoom(tracer::CameraSettings& c, float steps) {
  const glm::vec3 offset = c.eye - c.target;
  const float scale = std::pow(0.9f, steps);
  // Never onto the target: the view direction would vanish.
  if (glm::length(offset * scale) > 1e-6f) c.eye = c.target + offset * scale;
}

void fly(tracer::CameraSettings& c, float forward, float right, float up) {
  const Frame f = view_frame(c);
  const glm::vec3 shift = forward * f.forward + right * f.right + up * f.up;
  c.eye += shift;
  c.target += shift;
}

float fly_speed(const tracer::CameraSettings& camera, float scene_size, bool fast) {
  const float distance = glm::length(camera.target - camera.eye);
  const float size = std::isfinite(scene_size) && scene_size > 0.0f ? scene_size : 1.0f;
  const float speed = std::clamp(0.5f * distance, 1e-3f * size, 0.25f * size);
  return fast ? 4.0f * speed : speed;
}

}  // namespace tracelab
