#pragma once
// Where two images of one view differ. Per pixel, the largest absolute
// difference over the three channels of their display values (the values
// tracer::measure_error compares, in [0, 1]), and that difference in false
// colour on a perceptual ramp: near black for none, through purple, red and
// orange, to pale yellow at the scale (the shape of matplotlib's "inferno",
// whose lightness rises steadily, so a larger error always looks brighter).
// The viewer's difference view and `tracelab compare --diff-image` both use
// it; plain CPU code, so the tests check it without GL.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tracer/base/name_table.h"
#include "tracer/image/image.h"
#include "tracer/image/image_error.h"

namespace tracelab {

struct DifferenceImage {
  int width = 0;
  int height = 0;
  std::vector<float> values;  // per pixel, in [0, 1], row 0 at the top

  float at(int x, int y) const { return values[size_t(y) * size_t(width) + size_t(x)]; }
  float largest() const;
  // The value that `fraction` (0 to 1) of the pixels do not exceed (nearest rank).
  float percentile(double fraction) const;
};

// Throws tracer::InputError when the sizes differ.
DifferenceImage difference_image(const tracer::DisplayImage& a, const tracer::DisplayImage& b);

// What difference the ramp's top (pale yellow) stands for.
enum class DifferenceScale {
  largest,        // the largest difference in the image: every pixel below it
  percentile_99,  // 99% of the pixels below it: a few outliers do not darken the rest
  fixed,          // a value the user chose, to compare images on one scale
};
std::span<const tracer::NamedValue<DifferenceScale>> difference_scales();

// A scale never smaller than this: identical images stay at the ramp's
// bottom instead of dividing by zero. Half an 8-bit step.
inline constexpr float kSmallestDifferenceScale = 0.5f / 255.0f;

// The difference the ramp's top stands for; fixed_value for DifferenceScale::fixed.
float difference_scale(const DifferenceImage& difference, DifferenceScale scale, float fixed_value);

// The ramp's colour at t (clamped to [0, 1]), as 8-bit RGB.
std::array<uint8_t, 3> ramp_colour(float t);

// Each pixel's difference / scale on the ramp; opaque RGBA8.
tracer::Image false_colour(const DifferenceImage& difference, float scale);

}  // namespace tracelab
