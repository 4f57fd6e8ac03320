#pragma once
// The RGBA8 frame the tracer renders into and the app uploads as a texture.
#include <cstdint>
#include <string>
#include <vector>

namespace tracer {

// The largest image edge tracelab renders or reads, in pixels.
inline constexpr int kMaxImageEdge = 16384;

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

// The PNG file's bytes.
std::string encode_png(const Image& image);
// Writes a PNG as tracer/base/atomic_file.h writes (no reader ever sees half
// of it; nothing is lost on failure). Throws OutputError naming the path.
void write_png(const Image& image, const std::string& path);

// Reads a PNG (any channel count, as RGBA8) from a regular file. Its size is
// checked before a pixel is decoded: each edge at most kMaxImageEdge, and no
// more pixels than its compressed bytes can hold. Throws InputError naming
// the path.
Image read_png(const std::string& path);
Image decode_png(const std::string& bytes, const std::string& path);

// Pixels whose RGBA differ; -1 when the sizes differ.
long count_differing_pixels(const Image& a, const Image& b);

}  // namespace tracer
