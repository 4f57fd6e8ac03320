#pragma once
// The GLSL programs of shaders/, compiled into the program at build time
// (app/display/embed_shaders.cmake writes the definitions).
namespace tracelab::display {

extern const char* const shader_image_vert;  // shaders/image.vert
extern const char* const shader_image_frag;  // shaders/image.frag
extern const char* const shader_lines_vert;  // shaders/lines.vert
extern const char* const shader_lines_frag;  // shaders/lines.frag

}  // namespace tracelab::display
