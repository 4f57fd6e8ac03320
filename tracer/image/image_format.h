#pragma once
// Which image format a file name asks for, by its extension (any case):
// .exr and .pfm hold the linear float image, anything else is a PNG of the
// display bytes.
#include <string>

#include "tracer/image/float_image.h"

namespace tracer {

enum class ImageFormat { png, pfm, exr };

ImageFormat image_format_of(const std::string& path);
// A float format: the file holds linear radiance, not display bytes.
inline bool holds_float_image(ImageFormat format) { return format != ImageFormat::png; }

// An .exr or .pfm file (by image_format_of); throws InputError naming the
// path, also for a PNG name.
FloatImage read_float_image(const std::string& path);
// Writes image as .exr or .pfm (by image_format_of), atomically; throws
// OutputError naming the path, also for a PNG name.
void write_float_image(const FloatImage& image, const std::string& path);

}  // namespace tracer
