#include "tracer/image/float_image.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "tracer/base/atomic_file.h"
#include "tracer/base/error.h"
#include "tracer/base/read_file.h"
#include "tracer/image/image.h"

namespace tracer {

std::string encode_pfm(const FloatImage& image) {
  static_assert(std::endian::native == std::endian::little, "PFM is written little-endian");
  std::string bytes =
      "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
  const size_t row_bytes = sizeof(glm::vec3) * size_t(image.width);
  for (int y = image.height - 1; y >= 0; --y)  // PFM stores the bottom row first
    bytes.append(reinterpret_cast<const char*>(&image.at(0, y)), row_bytes);
  return bytes;
}

void write_pfm(const FloatImage& image, const std::string& path) {
  write_file_atomically(path, encode_pfm(image), "PFM");
}

FloatImage decode_pfm(const std::string& bytes, const std::string& path) {
  // "PF" <white> width <white> height <white> scale <one white character> data
  std::istringstream header(bytes.substr(0, 64));
  std::string magic;
  long long width = 0, height = 0;
  double scale = 0.0;
  header >> magic >> width >> height >> scale;
  if (magic != "PF" || !header || !std::isfinite(scale) || scale == 0.0)
    throw InputError(path + ": not a colour PFM (expected 'PF', a size and a scale)");
  if (width < 1 || height < 1 || width > kMaxImageEdge || height > kMaxImageEdge)
    throw InputError(path + ": PFM of " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels; each edge may be 1 to " + std::to_string(kMaxImageEdge));
  const size_t data_start = size_t(header.tellg()) + 1;  // the single white character
  const size_t data_bytes = sizeof(glm::vec3) * size_t(width) * size_t(height);
  // Checked before allocating: a short header must not claim gigabytes.
  if (bytes.size() < data_start || bytes.size() - data_start != data_bytes)
    throw InputError(path + ": PFM header says " + std::to_string(width) + "x" +
                     std::to_string(height) + " (" + std::to_string(data_bytes) +
                     " bytes of pixels) but the file holds " +
                     std::to_string(bytes.size() > data_start ? bytes.size() - data_start : 0));
  FloatImage image{int(width), int(height)};
  const size_t row_bytes = sizeof(glm::vec3) * size_t(width);
  for (int y = int(height) - 1, row = 0; y >= 0; --y, ++row)
    std::memcpy(&image.at(0, y), bytes.data() + data_start + size_t(row) * row_bytes, row_bytes);
  const bool little = scale < 0.0;
  if (little != (std::endian::native == std::endian::little))
    for (glm::vec3& p : image.rgb)
      for (int c = 0; c < 3; ++c)
        p[c] = std::bit_cast<float>(__builtin_bswap32(std::bit_cast<uint32_t>(p[c])));
  return image;
}

FloatImage read_pfm(const std::string& path) {
  return decode_pfm(read_regular_file(path, "PFM image", kMaxImageFileBytes), path);
}

}  // namespace tracer
