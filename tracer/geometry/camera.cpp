#include "tracer/geometry/camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <string>

#include "tracer/base/error.h"
#include "tracer/geometry/coordinate_range.h"
#include "tracer/geometry/ray_packet_lanes.h"
#include "tracer/geometry/unit_vector.h"
#include "tracer/geometry/vec3_lanes.h"

namespace tracer {

CameraSettings frame_bounds(const Aabb& bounds, float vertical_fov_degrees, float aspect) {
  CameraSettings camera;
  camera.vertical_fov_degrees = vertical_fov_degrees;
  if (bounds.empty()) return camera;
  const glm::vec3 extent = bounds.extent();
  const float half_tan = std::tan(glm::radians(vertical_fov_degrees) * 0.5f);
  const float half_size = 0.5f * std::max(extent.y, extent.x / std::max(aspect, 1e-3f));
  const float distance = half_size / half_tan * 1.05f + 0.5f * extent.z;
  camera.target = bounds.center();
  // A point-sized scene still needs the eye off the target; any real box keeps
  // its own distance, however small (a floor of 1e-3 broke scenes 1e-4 in size).
  camera.eye = camera.target + glm::vec3(0.0f, 0.0f, distance > 0.0f ? distance : 1e-3f);
  return camera;
}

namespace {

std::string text(const glm::vec3& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%g,%g,%g", double(v.x), double(v.y), double(v.z));
  return buffer;
}

}  // namespace

void validate_camera(const CameraSettings& s) {
  if (!within_view_range(s.eye) || !within_view_range(s.target) || !within_view_range(s.up))
    throw InputError("camera: eye " + text(s.eye) + " and target " + text(s.target) + " (up " +
                     text(s.up) +
                     ") must lie within +-4e12 (float ray arithmetic overflows beyond)");
  if (!(s.vertical_fov_degrees >= kMinFovDegrees && s.vertical_fov_degrees <= kMaxFovDegrees))
    throw InputError("camera: field of view " + std::to_string(s.vertical_fov_degrees) +
                     " degrees; it must be between 0.001 and 179.9");
  // In double, so that the test itself cannot overflow.
  const glm::dvec3 view_d = glm::dvec3(s.target) - glm::dvec3(s.eye);
  if (!(glm::length(view_d) > 0.0))
    throw InputError("camera: eye and target are the same point " + text(s.eye));
  if (!(glm::length(glm::cross(glm::normalize(view_d), glm::dvec3(s.up))) >
        1e-6 * glm::length(glm::dvec3(s.up))))
    throw InputError("camera: up " + text(s.up) + " is parallel to the view direction");
}

Camera::Camera(const CameraSettings& s, int width, int height)
    : eye_(s.eye), inv_width_(1.0f / float(width)), inv_height_(1.0f / float(height)) {
  validate_camera(s);
  const glm::vec3 view = s.target - s.eye;
  const glm::vec3 side = glm::cross(view, s.up);
  forward_ = unit_vector(view, glm::vec3(0.0f, 0.0f, -1.0f));
  const glm::vec3 right = unit_vector(side, glm::vec3(1.0f, 0.0f, 0.0f));
  const glm::vec3 up = glm::cross(right, forward_);
  const float half_height = std::tan(glm::radians(s.vertical_fov_degrees) * 0.5f);
  const float half_width = half_height * float(width) / float(height);
  right_ = right * half_width;
  up_ = up * half_height;
}

Ray Camera::primary_ray(int x, int y) const {
  return primary_ray_through(float(x) + 0.5f, float(y) + 0.5f);
}

void Camera::primary_packet(int x0, int y0, int columns, int rows, RayPacket& packet) const {
  // Each lane's pixel, built in registers (a vector loaded from floats just
  // stored one by one would wait on the stores). Spare lanes trace pixel
  // (x0, y0); they are not stored.
  const int used = columns * rows;
  const auto column_of = [&](int lane) { return lane < used ? lane % columns : 0; };
  const auto row_of = [&](int lane) { return lane < used ? lane / columns : 0; };
  const __m256i column = _mm256_setr_epi32(column_of(0), column_of(1), column_of(2), column_of(3),
                                           column_of(4), column_of(5), column_of(6), column_of(7));
  const __m256i row = _mm256_setr_epi32(row_of(0), row_of(1), row_of(2), row_of(3), row_of(4),
                                        row_of(5), row_of(6), row_of(7));
  const uint32_t lanes = used >= 8 ? 0xffu : (1u << used) - 1u;
  // float(x) + 0.5f as primary_ray() gives it: the int converts exactly.
  const __m256 half = _mm256_set1_ps(0.5f);
  const __m256 px =
      _mm256_add_ps(_mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(x0), column)), half);
  const __m256 py =
      _mm256_add_ps(_mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(y0), row)), half);
  // primary_ray_through()'s operations, in its order.
  const __m256 one = _mm256_set1_ps(1.0f), two = _mm256_set1_ps(2.0f);
  const __m256 sx =
      _mm256_sub_ps(_mm256_mul_ps(_mm256_mul_ps(two, px), _mm256_set1_ps(inv_width_)), one);
  const __m256 sy =
      _mm256_sub_ps(one, _mm256_mul_ps(_mm256_mul_ps(two, py), _mm256_set1_ps(inv_height_)));
  const Vec3Lanes v = Vec3Lanes::broadcast(forward_) + sx * Vec3Lanes::broadcast(right_) +
                      sy * Vec3Lanes::broadcast(up_);
  const Vec3Lanes d = _mm256_div_ps(one, _mm256_sqrt_ps(dot(v, v))) * v;  // glm::normalize
  const __m256 columns_of_rays[8] = {
      _mm256_set1_ps(eye_.x), _mm256_set1_ps(eye_.y),   _mm256_set1_ps(eye_.z), d.x, d.y, d.z,
      _mm256_setzero_ps(),    _mm256_set1_ps(kInfinity)};
  packet.count = 0;
  append_packet_rays(columns_of_rays, lanes, packet);
}

Ray Camera::primary_ray_through(float px, float py) const {
  const float sx = 2.0f * px * inv_width_ - 1.0f;
  const float sy = 1.0f - 2.0f * py * inv_height_;
  Ray ray;
  ray.origin = eye_;
  ray.direction = glm::normalize(forward_ + sx * right_ + sy * up_);
  return ray;
}

}  // namespace tracer

namespace tracer {

glm::mat4 Camera::world_to_clip(float near_distance) const {
  // right_ and up_ carry the half extents of the image plane at distance 1:
  // sx = dot(p - eye, right_) / (|right_|^2 w), sy likewise with up_.
  const glm::vec3 x_row = right_ / glm::dot(right_, right_);
  const glm::vec3 y_row = up_ / glm::dot(up_, up_);
  const glm::vec3 w_row = forward_;
  glm::mat4 m(0.0f);  // m[column][row]
  for (int c = 0; c < 3; ++c) {
    m[c][0] = x_row[c];
    m[c][1] = y_row[c];
    m[c][2] = w_row[c];
    m[c][3] = w_row[c];
  }
  m[3][0] = -glm::dot(x_row, eye_);
  m[3][1] = -glm::dot(y_row, eye_);
  m[3][2] = -glm::dot(w_row, eye_) - 2.0f * near_distance;  // z = w - 2 near
  m[3][3] = -glm::dot(w_row, eye_);
  return m;
}

}  // namespace tracer
