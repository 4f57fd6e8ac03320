#include "app/display/frame_texture.h"

#include <algorithm>

namespace tracelab::display {
namespace {

GLuint make_texture() {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  // Read with texelFetch only; nearest keeps the texture complete without mipmaps.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

}  // namespace

FrameTexture::FrameTexture() : colour_(make_texture()), cost_(make_texture()) {}

FrameTexture::~FrameTexture() {
  glDeleteTextures(1, &colour_);
  glDeleteTextures(1, &cost_);
}

void FrameTexture::upload_colour(const tracer::Image& image, int y0, int y1) {
  if (image.width <= 0 || image.height <= 0) return;
  glBindTexture(GL_TEXTURE_2D, colour_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (image.width != width_ || image.height != height_) {
    width_ = image.width;
    height_ = image.height;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.rgba.data());
    return;
  }
  y0 = std::clamp(y0, 0, height_);
  y1 = std::clamp(y1, y0, height_);
  if (y1 > y0)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, width_, y1 - y0, GL_RGBA, GL_UNSIGNED_BYTE,
                    image.pixel(0, y0));
}

void FrameTexture::upload_cost(const tracer::TraversalImage& costs, CostChannel channel, int y0,
                               int y1) {
  if (costs.width <= 0 || costs.height <= 0) return;
  const std::vector<uint32_t>& values =
      channel == CostChannel::boxes ? costs.boxes : costs.triangles;
  glBindTexture(GL_TEXTURE_2D, cost_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (costs.width != cost_width_ || costs.height != cost_height_) {
    cost_width_ = costs.width;
    cost_height_ = costs.height;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, cost_width_, cost_height_, 0, GL_RED_INTEGER,
                 GL_UNSIGNED_INT, values.data());
    return;
  }
  y0 = std::clamp(y0, 0, cost_height_);
  y1 = std::clamp(y1, y0, cost_height_);
  if (y1 > y0)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, cost_width_, y1 - y0, GL_RED_INTEGER, GL_UNSIGNED_INT,
                    &values[costs.index(0, y0)]);
}

}  // namespace tracelab::display
