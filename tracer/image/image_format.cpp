#include "tracer/image/image_format.h"

#include "tracer/base/error.h"
#include "tracer/base/file_extension.h"
#include "tracer/image/exr_image.h"

namespace tracer {

ImageFormat image_format_of(const std::string& path) {
  const std::string extension = lowercase_extension(path);
  if (extension == ".exr") return ImageFormat::exr;
  if (extension == ".pfm") return ImageFormat::pfm;
  return ImageFormat::png;
}

FloatImage read_float_image(const std::string& path) {
  switch (image_format_of(path)) {
    case ImageFormat::exr:
      return read_exr(path);
    case ImageFormat::pfm:
      return read_pfm(path);
    case ImageFormat::png:
      break;
  }
  throw InputError(path + ": not a float image name (expected .exr or .pfm)");
}

void write_float_image(const FloatImage& image, const std::string& path) {
  switch (image_format_of(path)) {
    case ImageFormat::exr:
      return write_exr(image, path);
    case ImageFormat::pfm:
      return write_pfm(image, path);
    case ImageFormat::png:
      break;
  }
  throw OutputError(path + ": not a float image name (expected .exr or .pfm)");
}

}  // namespace tracer
