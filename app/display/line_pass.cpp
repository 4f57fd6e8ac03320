#include "app/display/line_pass.h"

#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "app/display/shader_sources.h"

namespace tracelab::display {

LinePass::LinePass()
    : program_(shader_lines_vert, shader_lines_frag, "shaders/lines"),
      u_world_to_clip_(program_.uniform("u_world_to_clip")) {
  glGenVertexArrays(1, &vertex_array_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<const void*>(offsetof(LineVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(LineVertex),
                        reinterpret_cast<const void*>(offsetof(LineVertex, colour)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

LinePass::~LinePass() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vertex_array_);
}

void LinePass::upload(const std::vector<LineVertex>& vertices) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(LineVertex)),
               vertices.empty() ? nullptr : vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  vertex_count_ = GLsizei(vertices.size());
}

void LinePass::draw(const ScreenRect& rect, int window_height,
                    const glm::mat4& world_to_clip) const {
  if (vertex_count_ == 0 || rect.width <= 0 || rect.height <= 0) return;
  const int bottom = window_height - rect.y - rect.height;  // GL counts rows from the bottom
  glViewport(rect.x, bottom, rect.width, rect.height);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(program_.id());
  glUniformMatrix4fv(u_world_to_clip_, 1, GL_FALSE, glm::value_ptr(world_to_clip));
  glBindVertexArray(vertex_array_);
  glDrawArrays(GL_LINES, 0, vertex_count_);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace tracelab::display
