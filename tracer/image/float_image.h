#pragma once
// A linear RGB float frame, before clamping and gamma: what a reference image
// keeps, and what error measures compare against. Files are PFM (Portable
// Float Map: "PF", width height, scale < 0 for little-endian, rows bottom up).
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace tracer {

struct FloatImage {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> rgb;  // row 0 is the top row, as in Image

  FloatImage() = default;
  FloatImage(int w, int h) : width(w), height(h), rgb(size_t(w) * size_t(h), glm::vec3(0.0f)) {}
  glm::vec3& at(int x, int y) { return rgb[size_t(y) * size_t(width) + size_t(x)]; }
  const glm::vec3& at(int x, int y) const { return rgb[size_t(y) * size_t(width) + size_t(x)]; }
};

// PFM (little-endian, bottom row first), written as tracer/base/atomic_file.h
// writes. Reading checks the header's size against the file's before it
// allocates; both throw naming the path.
std::string encode_pfm(const FloatImage& image);
void write_pfm(const FloatImage& image, const std::string& path);
FloatImage decode_pfm(const std::string& bytes, const std::string& path);
FloatImage read_pfm(const std::string& path);

}  // namespace tracer
