#version 330 core
// World-space line segments projected with the traced frame's camera
// (tracer::Camera::world_to_clip) into the image's rectangle, so a box's
// edges land where the tracer sees them. The clip volume's near plane cuts
// whatever lies behind the eye.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_world_to_clip;
flat out vec4 v_colour;

void main() {
  gl_Position = u_world_to_clip * vec4(a_position, 1.0);
  v_colour = a_colour;
}
