#include "tracer/image/image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "tracer/base/error.h"
#include "tracer/image/atomic_file.h"

namespace tracer {

void write_png(const Image& image, const std::string& path) {
  write_file_atomically(path, "PNG", [&](const std::string& temporary) {
    return stbi_write_png(temporary.c_str(), image.width, image.height, 4, image.rgba.data(),
                          image.width * 4) != 0;
  });
}

Image read_png(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (!pixels) throw InputError(path + ": cannot read PNG: " + std::string(stbi_failure_reason()));
  Image image(width, height);
  std::copy_n(pixels, image.rgba.size(), image.rgba.begin());
  stbi_image_free(pixels);
  return image;
}

long count_differing_pixels(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return -1;
  long differing = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4)
    if (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] ||
        a.rgba[i + 2] != b.rgba[i + 2] || a.rgba[i + 3] != b.rgba[i + 3])
      ++differing;
  return differing;
}

}  // namespace tracer
