#include "tracer/image/image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include "tracer/base/atomic_file.h"
#include "tracer/base/error.h"
#include "tracer/base/read_file.h"

namespace tracer {

namespace {

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}

// Deflate's best case is about 1032 bytes out per byte in (RFC 1951's longest
// match, 258 bytes, in a code of 2 bits); a PNG claiming more pixels than that
// is lying and would make us allocate for nothing.
constexpr double kMaxDeflateRatio = 1032.0;

// Debian's libstb is built with every decoder, so stb would also parse PNM,
// GIF, PSD and more behind a .png name; its PNM reader crashed under the
// fuzzer. Only bytes that open with PNG's signature reach stb.
bool has_png_signature(const std::string& bytes) {
  static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
  return bytes.compare(0, sizeof(kSignature) - 1, kSignature, sizeof(kSignature) - 1) == 0;
}

}  // namespace

std::string encode_png(const Image& image) {
  std::string bytes;
  if (stbi_write_png_to_func(append_bytes, &bytes, image.width, image.height, 4, image.rgba.data(),
                             image.width * 4) == 0)
    throw OutputError("cannot encode a " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " PNG");
  return bytes;
}

void write_png(const Image& image, const std::string& path) {
  write_file_atomically(path, encode_png(image), "PNG");
}

Image decode_png(const std::string& bytes, const std::string& path) {
  if (bytes.size() > size_t(INT32_MAX)) throw InputError(path + ": PNG too large");
  if (!has_png_signature(bytes))
    throw InputError(path + ": not a PNG image (it does not start with PNG's signature)");
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int length = int(bytes.size());
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(data, length, &width, &height, &channels))
    throw InputError(path + ": not a PNG image (" + std::string(stbi_failure_reason()) + ")");
  if (width < 1 || height < 1 || width > kMaxImageEdge || height > kMaxImageEdge)
    throw InputError(path + ": PNG of " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels; each edge may be 1 to " + std::to_string(kMaxImageEdge));
  if (double(width) * double(height) > double(bytes.size()) * kMaxDeflateRatio)
    throw InputError(path + ": PNG claims " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels, more than its " + std::to_string(bytes.size()) + " bytes can hold");
  int got_width = 0, got_height = 0;
  stbi_uc* pixels = stbi_load_from_memory(data, length, &got_width, &got_height, &channels, 4);
  if (!pixels) throw InputError(path + ": cannot read PNG: " + std::string(stbi_failure_reason()));
  Image image(got_width, got_height);
  std::copy_n(pixels, image.rgba.size(), image.rgba.begin());
  stbi_image_free(pixels);
  return image;
}

Image read_png(const std::string& path) {
  return decode_png(read_regular_file(path, "PNG image", kMaxImageFileBytes), path);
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
