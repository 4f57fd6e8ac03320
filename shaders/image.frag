#version 330 core
// Shows the tracer's frame in its rectangle of the window, one texel per
// pixel when the sizes match (texelFetch, no filtering, so the screen shows
// the tracer's bytes exactly), nearest texel otherwise.
//   colour mode: the bytes as uploaded, untouched: exposure, tone curve and
//   gamma were applied on the CPU (app/display/toned_frame.h), so the screen
//   shows exactly the bytes `render` writes with the same settings.
//   heat-map mode: a pixel's traversal cost (boxes or triangles its rays
//   tested), log scaled against the frame's largest, in false colour.
//   split mode: colour mode, from u_image left of the divider and from
//   u_second (B of the A/B comparison, the same size) right of it.
uniform sampler2D u_image;
uniform usampler2D u_cost;
uniform sampler2D u_second;      // split mode: the right side's image
uniform int u_split_x;           // split mode: the divider, pixels from the rectangle's left
uniform ivec4 u_rect;            // x, y (window pixels, bottom-left origin), width, height
uniform ivec2 u_texture_size;
uniform int u_mode;              // 0: colour, 1: heat map, 2: split
uniform float u_cost_log_max;    // log2(1 + largest cost in the frame), at least 1

out vec4 frag_colour;

// A perceptually ordered ramp: black, blue, magenta, orange, yellow, white.
vec3 heat_colour(float v) {
  const vec3 stops[6] = vec3[6](vec3(0.0, 0.0, 0.0), vec3(0.12, 0.10, 0.55),
                                vec3(0.62, 0.15, 0.55), vec3(0.93, 0.38, 0.20),
                                vec3(0.99, 0.80, 0.20), vec3(1.0, 1.0, 0.95));
  float x = clamp(v, 0.0, 1.0) * 5.0;
  int i = min(int(x), 4);
  return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy) - u_rect.xy;
  ivec2 texel = ivec2((vec2(p) + 0.5) * vec2(u_texture_size) / vec2(u_rect.zw));
  texel = clamp(texel, ivec2(0), u_texture_size - 1);
  texel.y = u_texture_size.y - 1 - texel.y;  // the tracer's row 0 is the top row
  if (u_mode == 1) {
    float cost = float(texelFetch(u_cost, texel, 0).r);
    frag_colour = vec4(heat_colour(log2(1.0 + cost) / u_cost_log_max), 1.0);
    return;
  }
  frag_colour = u_mode == 2 && p.x >= u_split_x ? texelFetch(u_second, texel, 0)
                                                : texelFetch(u_image, texel, 0);
}
