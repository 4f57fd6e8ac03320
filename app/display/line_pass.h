#pragma once
// Draws coloured world-space line segments over the image's rectangle with
// the programs shaders/lines.*: the BVH overlay's boxes. The caller gives
// the traced frame's camera as tracer::Camera::world_to_clip.
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "app/display/gl_api.h"
#include "app/display/screen_rect.h"
#include "app/display/shader_program.h"

namespace tracelab::display {

struct LineVertex {
  glm::vec3 position;  // world space
  uint8_t colour[4];   // RGBA
};
static_assert(sizeof(LineVertex) == 16);

class LinePass {
 public:
  LinePass();
  ~LinePass();
  LinePass(const LinePass&) = delete;
  LinePass& operator=(const LinePass&) = delete;

  // Segment k runs from vertices[2k] to vertices[2k + 1].
  void upload(const std::vector<LineVertex>& vertices);
  // rect is in top-left-origin window pixels.
  void draw(const ScreenRect& rect, int window_height, const glm::mat4& world_to_clip) const;
  size_t segments() const { return size_t(vertex_count_) / 2; }

 private:
  ShaderProgram program_;
  GLuint vertex_array_ = 0;
  GLuint buffer_ = 0;
  GLsizei vertex_count_ = 0;
  GLint u_world_to_clip_;
};

}  // namespace tracelab::display
