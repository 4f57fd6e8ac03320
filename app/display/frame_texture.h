#pragma once
// The tracer's frame on the GPU: its RGBA8 pixels, and one traversal-cost
// channel (boxes or triangles tested) for the heat map. Rows are uploaded as
// they arrive, with glTexSubImage2D; a new size reallocates.
#include "app/display/gl_api.h"
#include "tracer/image/image.h"
#include "tracer/render/traversal_image.h"

namespace tracelab::display {

enum class CostChannel { boxes, triangles };

class FrameTexture {
 public:
  FrameTexture();
  ~FrameTexture();
  FrameTexture(const FrameTexture&) = delete;
  FrameTexture& operator=(const FrameTexture&) = delete;

  // Uploads rows y0 <= y < y1 of image (all of it when the size changed).
  void upload_colour(const tracer::Image& image, int y0, int y1);
  // Same for one channel of the costs.
  void upload_cost(const tracer::TraversalImage& costs, CostChannel channel, int y0, int y1);

  GLuint colour() const { return colour_; }
  GLuint cost() const { return cost_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }

 private:
  GLuint colour_ = 0;
  GLuint cost_ = 0;
  int width_ = 0, height_ = 0;  // of the colour texture
  int cost_width_ = 0, cost_height_ = 0;
};

}  // namespace tracelab::display
