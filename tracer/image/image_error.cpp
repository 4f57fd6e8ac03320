#include "tracer/image/image_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tracer/base/error.h"
#include "tracer/image/image_format.h"

namespace tracer {

DisplayImage to_display(const Image& image) {
  DisplayImage out{image.width, image.height, {}};
  out.rgb.reserve(size_t(image.width) * size_t(image.height) * 3);
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) out.rgb.push_back(float(image.rgba[i + size_t(c)]) / 255.0f);
  return out;
}

DisplayImage to_display(const FloatImage& image) {
  DisplayImage out{image.width, image.height, {}};
  out.rgb.reserve(image.rgb.size() * 3);
  for (const glm::vec3& p : image.rgb)
    for (int c = 0; c < 3; ++c) {
      const float v = std::isnan(p[c]) ? 0.0f : std::clamp(p[c], 0.0f, 1.0f);
      out.rgb.push_back(std::pow(v, 1.0f / 2.2f));  // tracer::encode_channel without rounding
    }
  return out;
}

DisplayImage load_display_image(const std::string& path) {
  if (holds_float_image(image_format_of(path))) return to_display(read_float_image(path));
  return to_display(read_png(path));
}

ImageError measure_error(const DisplayImage& image, const DisplayImage& reference) {
  if (image.width != reference.width || image.height != reference.height)
    throw InputError("images differ in size: " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " and " + std::to_string(reference.width) +
                     "x" + std::to_string(reference.height));
  ImageError e;
  e.pixels = long(image.width) * long(image.height);
  double squares = 0.0, absolutes = 0.0;
  constexpr double kHalfStep = 0.5 / 255.0;
  for (size_t p = 0; p < size_t(e.pixels); ++p) {
    bool differs = false;
    for (size_t c = 0; c < 3; ++c) {
      const double d = std::fabs(double(image.rgb[p * 3 + c]) - double(reference.rgb[p * 3 + c]));
      squares += d * d;
      absolutes += d;
      e.max_absolute = std::max(e.max_absolute, d);
      differs |= d >= kHalfStep;
    }
    e.differing_pixels += differs ? 1 : 0;
  }
  const double values = double(std::max<long>(e.pixels, 1)) * 3.0;
  e.rmse = std::sqrt(squares / values);
  e.mean_absolute = absolutes / values;
  e.psnr_db =
      e.rmse > 0.0 ? 20.0 * std::log10(1.0 / e.rmse) : std::numeric_limits<double>::infinity();
  return e;
}

}  // namespace tracer
