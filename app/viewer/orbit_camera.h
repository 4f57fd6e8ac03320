#pragma once
// The viewer's camera moves: orbit around the target, pan, zoom and fly. Each
// one edits a CameraSettings in place, starting from its exact values, so an
// untouched camera renders exactly what `tracelab render` renders with it.
#include "tracer/geometry/camera.h"

namespace tracelab {

// Turns the eye around the target: yaw about the up vector, pitch about the
// camera's right axis, stopping short of the poles so up never flips.
void orbit(tracer::CameraSettings& camera, float yaw_radians, float pitch_radians);
// Moves eye and target together across the view; dx, dy are fractions of the
// view's height at the target's distance (so a drag follows the cursor).
void pan(tracer::CameraSettings& camera, float dx, float dy);
// Moves the eye towards the target (steps > 0) or away, by 10% per step.
void zoom(tracer::CameraSettings& camera, float steps);
// Moves eye and target along the view (forward), right and up by distances in
// scene units.
void fly(tracer::CameraSettings& camera, float forward, float right, float up);

// How fast flying moves, scene units per second: half the eye's distance to
// its target (a close view moves finely, a far one quickly), at most a
// quarter of the scene's size (the diagonal of its box), at least a
// thousandth; fast (Shift held): four times that.
float fly_speed(const tracer::CameraSettings& camera, float scene_size, bool fast);

}  // namespace tracelab
