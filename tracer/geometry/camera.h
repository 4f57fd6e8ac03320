#pragma once
// A pinhole camera: one ray through the centre of each pixel.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "tracer/geometry/aabb.h"
#include "tracer/geometry/ray.h"
#include "tracer/geometry/ray_packet.h"

namespace tracer {

// A field of view tracelab can trace: narrower, the auto-framed eye moves
// out past any range (tan(0.0005 degrees) is 9e-6); at 180 the image plane
// is infinitely wide.
inline constexpr float kMinFovDegrees = 0.001f;
inline constexpr float kMaxFovDegrees = 179.9f;

struct CameraSettings {
  glm::vec3 eye{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float vertical_fov_degrees = 45.0f;
  bool operator==(const CameraSettings&) const = default;
};

// Looks at the box from +z (the open side of a Cornell box), far enough back
// that the whole box fits the vertical field of view.
CameraSettings frame_bounds(const Aabb& bounds, float vertical_fov_degrees, float aspect);

// Throws InputError unless a Camera can trace these settings: eye, target and
// up within +-kMaxViewCoordinate, a field of view in range, the eye off the
// target and up off the view direction.
void validate_camera(const CameraSettings& settings);

class Camera {
 public:
  Camera(const CameraSettings& settings, int width, int height);
  // Through the centre of pixel (x, y), y = 0 the top row.
  Ray primary_ray(int x, int y) const;
  // primary_ray() of a block of columns x rows pixels (at most 8) from
  // (x0, y0), row by row into packet.rays, the same rays bit for bit in AVX
  // lanes, each written as one row (append_packet_rays).
  void primary_packet(int x0, int y0, int columns, int rows, RayPacket& packet) const;
  // Through the point (px, py) of the image, in pixels from its top-left
  // corner: primary_ray(x, y) is primary_ray_through(x + 0.5, y + 0.5).
  Ray primary_ray_through(float px, float py) const;
  // The inverse of primary_ray_through as a matrix, for drawing over the
  // image: clip = M * (p, 1) has clip.xy / clip.w = (2 px / width - 1,
  // 1 - 2 py / height) for the image point (px, py) a world point p lies on,
  // and clip.w = p's distance along the view direction. clip.z / clip.w runs
  // from -1 at near_distance to 1 at infinity, so clipping to -w <= z cuts
  // what lies behind the eye (OpenGL's clip volume).
  glm::mat4 world_to_clip(float near_distance) const;

 private:
  glm::vec3 eye_;
  glm::vec3 forward_;
  glm::vec3 right_;  // scaled to the half-width of the image plane at distance 1
  glm::vec3 up_;     // scaled to its half-height
  float inv_width_;
  float inv_height_;
};

}  // namespace tracer
