#pragma once
// How far an image is from another (usually a reference): RMSE, PSNR, mean
// and largest absolute error, and how many pixels differ at all. Both are
// compared as what a display shows: values in [0, 1] after clamping and the
// tracer's gamma 1/2.2, so an 8-bit PNG and a float reference meet on equal
// terms, and two PNGs are "identical" exactly when their bytes are.
#include <string>
#include <vector>

#include "tracer/image/float_image.h"
#include "tracer/image/image.h"

namespace tracer {

struct DisplayImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // display values in [0, 1], 3 per pixel, row 0 at the top
};

DisplayImage to_display(const Image& image);       // bytes / 255
DisplayImage to_display(const FloatImage& image);  // clamp, then gamma 1/2.2, no rounding
// A .exr or .pfm file (by image_format_of), else a PNG; throws InputError
// naming the path.
DisplayImage load_display_image(const std::string& path);

struct ImageError {
  double rmse = 0.0;     // over all channels of all pixels
  double psnr_db = 0.0;  // 20 log10(1 / rmse); infinite when identical
  double mean_absolute = 0.0;
  double max_absolute = 0.0;
  long differing_pixels = 0;  // some channel off by at least half an 8-bit step
  long pixels = 0;
  double differing_share() const {
    return pixels ? double(differing_pixels) / double(pixels) : 0.0;
  }
};

// Throws InputError when the sizes differ.
ImageError measure_error(const DisplayImage& image, const DisplayImage& reference);

}  // namespace tracer
