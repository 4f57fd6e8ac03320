#include "app/display/image_pass.h"

#include <algorithm>
#include <cmath>

#include "app/display/shader_sources.h"

namespace tracelab::display {

ImagePass::ImagePass()
    : program_(shader_image_vert, shader_image_frag, "shaders/image"),
      u_image_(program_.uniform("u_image")),
      u_cost_(program_.uniform("u_cost")),
      u_rect_(program_.uniform("u_rect")),
      u_texture_size_(program_.uniform("u_texture_size")),
      u_mode_(program_.uniform("u_mode")),
      u_cost_log_max_(program_.uniform("u_cost_log_max")),
      u_second_(program_.uniform("u_second")),
      u_split_x_(program_.uniform("u_split_x")) {
  glGenVertexArrays(1, &empty_vertex_array_);
}

ImagePass::~ImagePass() { glDeleteVertexArrays(1, &empty_vertex_array_); }

void ImagePass::draw(const FrameTexture& texture, const ScreenRect& rect, int window_height,
                     const DisplaySettings& settings, uint32_t max_cost) const {
  draw_mode(settings.heat_map ? Mode::heat_map : Mode::colour, texture, texture.colour(), 0, rect,
            window_height, max_cost);
}

void ImagePass::draw_split(const FrameTexture& left, const FrameTexture& right, int split_x,
                           const ScreenRect& rect, int window_height) const {
  if (left.width() != right.width() || left.height() != right.height()) return;
  draw_mode(Mode::split, left, right.colour(), split_x, rect, window_height, 0);
}

void ImagePass::draw_mode(Mode mode, const FrameTexture& texture, GLuint second, int split_x,
                          const ScreenRect& rect, int window_height, uint32_t max_cost) const {
  if (texture.empty() || rect.width <= 0 || rect.height <= 0) return;
  const int bottom = window_height - rect.y - rect.height;  // GL counts rows from the bottom
  glViewport(rect.x, bottom, rect.width, rect.height);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(program_.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture.colour());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, texture.cost());
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, second);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(u_image_, 0);
  glUniform1i(u_cost_, 1);
  glUniform1i(u_second_, 2);
  glUniform1i(u_split_x_, split_x);
  glUniform4i(u_rect_, rect.x, bottom, rect.width, rect.height);
  glUniform2i(u_texture_size_, texture.width(), texture.height());
  glUniform1i(u_mode_, int(mode));
  glUniform1f(u_cost_log_max_, std::max(1.0f, std::log2(1.0f + float(max_cost))));
  glBindVertexArray(empty_vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace tracelab::display
