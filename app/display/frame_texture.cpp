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

namespace {

// Rows y0 <= y < y1 of a width x height image whose pixels are `pixel_bytes`
// apart, row 0 at `data`; a new size reallocates and uploads all of it.
void upload_rows(GLuint texture, GLint internal_format, GLenum format, GLenum type,
                 const void* data, size_t pixel_bytes, int width, int height, int y0, int y1,
                 int& texture_width, int& texture_height) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (width != texture_width || height != texture_height) {
    texture_width = width;
    texture_height = height;
    glTexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, format, type, data);
    return;
  }
  y0 = std::clamp(y0, 0, height);
  y1 = std::clamp(y1, y0, height);
  if (y1 > y0)
    glTexSubImage2D(
        GL_TEXTURE_2D, 0, 0, y0, width, y1 - y0, format, type,
        static_cast<const unsigned char*>(data) + size_t(y0) * size_t(width) * pixel_bytes);
}

}  // namespace

void FrameTexture::upload_colour(const tracer::Image& image, int y0, int y1) {
  if (image.width <= 0 || image.height <= 0) return;
  upload_rows(colour_, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data(), 4, image.width,
              image.height, y0, y1, width_, height_);
}

void FrameTexture::upload_cost(const tracer::TraversalImage& costs, CostChannel channel, int y0,
                               int y1) {
  if (costs.width <= 0 || costs.height <= 0) return;
  const std::vector<uint32_t>& values =
      channel == CostChannel::boxes ? costs.boxes : costs.triangles;
  upload_rows(cost_, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, values.data(), sizeof(uint32_t),
              costs.width, costs.height, y0, y1, cost_width_, cost_height_);
}

}  // namespace tracelab::display
