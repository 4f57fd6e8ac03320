#pragma once
// The running mean of a frame's progressive passes (RenderSettings::pass):
// the viewer's accumulation while the camera and settings stay still, and its
// low-priority reference. Sums in double so 1024 passes lose nothing a float
// image could show; the mean is the sum times 1 / passes, per channel.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "tracer/image/float_image.h"
#include "tracer/image/image.h"

namespace tracer {

class ProgressiveAccumulator {
 public:
  void reset();  // no passes; the next add() may bring any size
  // Adds one pass's linear image; a pass of another size starts again from it.
  void add(const FloatImage& pass);

  int passes() const { return passes_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // The mean of the passes added since the last reset (empty when none).
  FloatImage mean() const;
  // The mean encoded as the Renderer encodes a frame (encode_channel), so one
  // pass gives exactly the bytes of that pass's frame.
  void encode(Image& out) const;

 private:
  int passes_ = 0;
  int width_ = 0;
  int height_ = 0;
  std::vector<glm::dvec3> sum_;
};

}  // namespace tracer
