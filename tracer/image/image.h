#pragma once
// The RGBA8 frame the tracer renders into and the app uploads as a texture.
#include <cstdint>
#include <string>
#include <vector>

namespace tracer {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // row 0 is the top row

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(size_t(w) * size_t(h) * 4, 0) {}
  uint8_t* pixel(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
  const uint8_t* pixel(int x, int y) const {
    return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
  }
  bool operator==(const Image&) const = default;
};

// Writes a PNG through a temporary file and a rename, so no reader ever sees
// half a file. Throws InputError naming the path when it cannot.
void write_png(const Image& image, const std::string& path);

// Reads a PNG (any channel count, as RGBA8). Throws InputError naming the
// path when it cannot.
Image read_png(const std::string& path);

// Pixels whose RGBA differ; -1 when the sizes differ.
long count_differing_pixels(const Image& a, const Image& b);

}  // namespace tracer
