#include "app/display/window_capture.h"

#include <cstring>
#include <vector>

#include "app/display/gl_api.h"

namespace tracelab::display {

tracer::Image read_back_buffer(int width, int height) {
  tracer::Image image(width, height);
  std::vector<uint8_t> bottom_up(image.rgba.size());
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  const size_t row_bytes = size_t(width) * 4;
  for (int y = 0; y < height; ++y)  // GL's row 0 is the bottom one
    std::memcpy(image.pixel(0, y), &bottom_up[size_t(height - 1 - y) * row_bytes], row_bytes);
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // opaque PNG
  return image;
}

}  // namespace tracelab::display
