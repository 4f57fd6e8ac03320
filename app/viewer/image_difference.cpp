#include "app/viewer/image_difference.h"

#include <algorithm>
#include <cmath>

#include "tracer/base/error.h"

namespace tracelab {
namespace {

// The ramp's stops, evenly spaced, in 0..1 RGB: close to matplotlib's
// inferno sampled at eighths (its lightness rises monotonically).
constexpr float kRampStops[9][3] = {
    {0.001f, 0.000f, 0.014f}, {0.106f, 0.047f, 0.255f}, {0.258f, 0.039f, 0.406f},
    {0.416f, 0.091f, 0.433f}, {0.578f, 0.148f, 0.404f}, {0.736f, 0.216f, 0.330f},
    {0.865f, 0.317f, 0.226f}, {0.955f, 0.470f, 0.100f}, {0.988f, 0.998f, 0.645f}};
constexpr int kRampSegments = 8;

}  // namespace

std::span<const tracer::NamedValue<DifferenceScale>> difference_scales() {
  static constexpr tracer::NamedValue<DifferenceScale> kRows[] = {
      {DifferenceScale::largest, "max", "the largest difference is the ramp's top"},
      {DifferenceScale::percentile_99, "p99", "99% of the pixels lie below the ramp's top"},
      {DifferenceScale::fixed, "fixed", "a scale of your choice, the same for every pair"},
  };
  return kRows;
}

float DifferenceImage::largest() const {
  return values.empty() ? 0.0f : *std::max_element(values.begin(), values.end());
}

float DifferenceImage::percentile(double fraction) const {
  if (values.empty()) return 0.0f;
  std::vector<float> sorted = values;
  const double rank = std::ceil(std::clamp(fraction, 0.0, 1.0) * double(sorted.size()));
  const size_t at = size_t(std::clamp(rank, 1.0, double(sorted.size()))) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + long(at), sorted.end());
  return sorted[at];
}

DifferenceImage difference_image(const tracer::DisplayImage& a, const tracer::DisplayImage& b) {
  if (a.width != b.width || a.height != b.height)
    throw tracer::InputError("images differ in size: " + std::to_string(a.width) + "x" +
                             std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                             std::to_string(b.height));
  DifferenceImage d{a.width, a.height, {}};
  const size_t pixels = size_t(a.width) * size_t(a.height);
  d.values.resize(pixels);
  for (size_t p = 0; p < pixels; ++p) {
    float most = 0.0f;
    for (size_t c = 0; c < 3; ++c)
      most = std::max(most, std::fabs(a.rgb[p * 3 + c] - b.rgb[p * 3 + c]));
    d.values[p] = most;
  }
  return d;
}

float difference_scale(const DifferenceImage& difference, DifferenceScale scale,
                       float fixed_value) {
  const float value = scale == DifferenceScale::largest         ? difference.largest()
                      : scale == DifferenceScale::percentile_99 ? difference.percentile(0.99)
                                                                : fixed_value;
  return std::max(std::isfinite(value) ? value : 1.0f, kSmallestDifferenceScale);
}

std::array<uint8_t, 3> ramp_colour(float t) {
  const float x = (std::isnan(t) ? 0.0f : std::clamp(t, 0.0f, 1.0f)) * float(kRampSegments);
  const int i = std::min(int(x), kRampSegments - 1);
  const float f = x - float(i);
  std::array<uint8_t, 3> rgb{};
  for (int c = 0; c < 3; ++c) {
    const float v = kRampStops[i][c] + (kRampStops[i + 1][c] - kRampStops[i][c]) * f;
    rgb[size_t(c)] = uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  }
  return rgb;
}

tracer::Image false_colour(const DifferenceImage& difference, float scale) {
  tracer::Image image(difference.width, difference.height);
  const float inverse = 1.0f / std::max(scale, kSmallestDifferenceScale);
  for (size_t p = 0; p < difference.values.size(); ++p) {
    const std::array<uint8_t, 3> rgb = ramp_colour(difference.values[p] * inverse);
    std::copy(rgb.begin(), rgb.end(), &image.rgba[p * 4]);
    image.rgba[p * 4 + 3] = 255;
  }
  return image;
}

}  // namespace tracelab
