#include "tracer/image/float_image.h"

#include <bit>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tracer/base/error.h"
#include "tracer/image/atomic_file.h"

namespace tracer {

void write_pfm(const FloatImage& image, const std::string& path) {
  static_assert(std::endian::native == std::endian::little, "PFM is written little-endian");
  write_file_atomically(path, "PFM", [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << "PF\n" << image.width << " " << image.height << "\n-1.0\n";
    for (int y = image.height - 1; y >= 0; --y)  // PFM stores the bottom row first
      out.write(reinterpret_cast<const char*>(&image.at(0, y)),
                std::streamsize(sizeof(glm::vec3) * size_t(image.width)));
    return bool(out);
  });
}

FloatImage read_pfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::string magic;
  int width = 0, height = 0;
  double scale = 0.0;
  in >> magic >> width >> height >> scale;
  if (magic != "PF" || !in || width <= 0 || height <= 0 || width > 1 << 15 || height > 1 << 15 ||
      scale == 0.0)
    throw InputError(path + ": not a colour PFM (expected 'PF', a size and a scale)");
  in.get();  // the single whitespace before the data
  FloatImage image(width, height);
  const bool little = scale < 0.0;
  for (int y = height - 1; y >= 0; --y) {
    in.read(reinterpret_cast<char*>(&image.at(0, y)),
            std::streamsize(sizeof(glm::vec3) * size_t(width)));
    if (!in) throw InputError(path + ": PFM data ends early");
  }
  if (little != (std::endian::native == std::endian::little))
    for (glm::vec3& p : image.rgb)
      for (int c = 0; c < 3; ++c)
        p[c] = std::bit_cast<float>(__builtin_bswap32(std::bit_cast<uint32_t>(p[c])));
  return image;
}

}  // namespace tracer
