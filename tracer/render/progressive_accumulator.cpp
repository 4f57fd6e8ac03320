#include "tracer/render/progressive_accumulator.h"

#include "tracer/image/display_encoding.h"

namespace tracer {

void ProgressiveAccumulator::reset() {
  passes_ = 0;
  width_ = height_ = 0;
  sum_.clear();
}

void ProgressiveAccumulator::add(const FloatImage& pass) {
  if (pass.width != width_ || pass.height != height_) {
    reset();
    width_ = pass.width;
    height_ = pass.height;
  }
  if (passes_ == 0) sum_.assign(pass.rgb.size(), glm::dvec3(0.0));
  for (size_t i = 0; i < sum_.size(); ++i) sum_[i] += glm::dvec3(pass.rgb[i]);
  ++passes_;
}

FloatImage ProgressiveAccumulator::mean() const {
  FloatImage out(width_, height_);
  if (passes_ == 0) return out;
  const double inverse = 1.0 / double(passes_);
  for (size_t i = 0; i < sum_.size(); ++i) out.rgb[i] = glm::vec3(sum_[i] * inverse);
  return out;
}

void ProgressiveAccumulator::encode(Image& out) const {
  const FloatImage m = mean();
  if (out.width != width_ || out.height != height_) out = Image(width_, height_);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const glm::vec3& c = m.at(x, y);
      uint8_t* p = out.pixel(x, y);
      p[0] = encode_channel(c.r);
      p[1] = encode_channel(c.g);
      p[2] = encode_channel(c.b);
      p[3] = 255;
    }
}

}  // namespace tracer
