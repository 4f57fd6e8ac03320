#pragma once
// What tracelab shows of a scene when the user gives no camera or no light:
// a first frame with lit, shaded surfaces, whatever the scene.
//
// The camera. An object (a dragon, a teapot) or a box open on one side (a
// Cornell box) is looked at from +z, outside its bounding box
// (frame_bounds). An interior (Sponza, Sibenik) would show only its outer
// wall from there, so the eye goes inside. The rule: the scene is an
// interior when rays from its box centre in the horizontal plane (y is up,
// as the camera's default up) meet the FRONT of a surface (its winding
// faces the centre) in at least kInteriorMinHits of kInteriorRays
// directions: walled in all around, as a room is, whatever its roof (open to
// the sky in Sponza). A Cornell box's open side lets a quarter of them out;
// an object's centre lies inside it, where rays meet back faces. Inside,
// the eye looks along the box's longer horizontal axis, towards the side
// the centre sees farther along it, from halfway between the centre and the
// first surface behind it (so in open space), at the centre.
//
// A camera the file gives (glTF) is used as it is, instead of either.
//
// The light. With emissive triangles (Ke): just below their centroid, as
// before. Without: a key light near the eye, up and to the left of it by
// kKeyLightOffset of the eye's distance to the target, so the surfaces the
// camera sees are lit and their shading varies with the normal.
#include <glm/vec3.hpp>
#include <optional>

#include "tracer/geometry/aabb.h"
#include "tracer/geometry/camera.h"
#include "tracer/scene/scene.h"

namespace tracer {

inline constexpr int kInteriorRays = 16;
inline constexpr int kInteriorMinHits = 15;  // one may leave: a door, a window
inline constexpr float kKeyLightOffset = 0.3f;

// What the automatic camera and light need, computed once per scene: a
// pass over the triangles for the emitters and kInteriorRays + 2 brute-force
// rays over all of them (a few ms for 100k triangles).
struct AutomaticView {
  Aabb bounds;
  bool interior = false;
  glm::vec3 interior_eye{0.0f};               // when interior
  glm::vec3 interior_target{0.0f};            // the box centre
  std::optional<glm::vec3> emitter_light;     // just below the emitters' centroid
  std::optional<CameraSettings> file_camera;  // Scene::camera
};

AutomaticView automatic_view(const Scene& scene);

// The camera `tracelab render` uses when given none.
CameraSettings automatic_camera(const AutomaticView& view, float vertical_fov_degrees,
                                float aspect);

// The light used when the user gives none, for a frame seen by this camera.
PointLight default_light(const AutomaticView& view, const CameraSettings& camera);

}  // namespace tracer
