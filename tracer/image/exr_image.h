#pragma once
// OpenEXR files of a FloatImage, through the reference implementation
// (Debian's libopenexr-dev, 3.1), in memory both ways so that writing goes
// through tracer/base/atomic_file.h like every other output.
//   Written: one part, scan lines, channels R, G, B as 32-bit float, ZIP
//   compression (lossless), so a frame reads back bit for bit.
//   Read: one-part scan-line files (what renderers write for frames) with R,
//   G and B channels of any pixel type (half, float, uint); other channels are
//   ignored. Tiled, deep and multi-part files are refused by name.
// Reading is hostile input: the header is walked here before the library
// sees a byte (every attribute's size within the file, each edge at most
// kMaxImageEdge, at most kMaxExrChannels channels, no more decoded bytes than
// compression can give for the file's size, the offset table present), so
// the library never allocates for a size the file cannot back.
#include <string>

#include "tracer/image/float_image.h"

namespace tracer {

inline constexpr int kMaxExrChannels = 64;

std::string encode_exr(const FloatImage& image);
void write_exr(const FloatImage& image, const std::string& path);
// Throw InputError naming the path.
FloatImage decode_exr(const std::string& bytes, const std::string& path);
FloatImage read_exr(const std::string& path);

}  // namespace tracer
