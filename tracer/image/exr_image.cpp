#include "tracer/image/exr_image.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>

#include "tracer/base/atomic_file.h"
#include "tracer/base/error.h"
#include "tracer/base/read_file.h"
#include "tracer/image/image.h"

namespace tracer {
namespace {

// --- Memory streams: the library reads and writes through these ------------

class MemoryInput : public Imf::IStream {
 public:
  explicit MemoryInput(const std::string& bytes) : Imf::IStream("memory"), bytes_(bytes) {}
  bool read(char c[], int n) override {
    if (n < 0 || position_ > bytes_.size() || bytes_.size() - position_ < size_t(n))
      throw std::runtime_error("the file ends early");
    std::memcpy(c, bytes_.data() + position_, size_t(n));
    position_ += size_t(n);
    return position_ < bytes_.size();
  }
  uint64_t tellg() override { return position_; }
  void seekg(uint64_t position) override { position_ = position; }  // read() checks it

 private:
  const std::string& bytes_;
  uint64_t position_ = 0;
};

class MemoryOutput : public Imf::OStream {
 public:
  MemoryOutput() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (bytes_.size() < position_ + size_t(n)) bytes_.resize(position_ + size_t(n));
    std::memcpy(bytes_.data() + position_, c, size_t(n));
    position_ += size_t(n);
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t position) override { position_ = position; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
  uint64_t position_ = 0;
};

// --- What the header claims, read here before the library reads it ---------

// OpenEXR's compressions, by the header's byte, and the scan lines each
// compresses together (the file's offset table has one entry per such chunk).
constexpr int kLinesPerChunk[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
constexpr int kCompressions = int(std::size(kLinesPerChunk));
// The most decoded bytes each compression can give per byte of the file, so
// that a header claiming more pixels than the file can hold is refused
// before anything is allocated: none 1 (the pixels are the bytes); RLE 64
// (a run of 128 in 2 bytes); the rest deflate's best case, about 1032 (as
// tracer/image/image.cpp's PNG bound; a PIZ or DWA file of one flat colour
// might compress further and would be refused).
constexpr double kMaxCompressionRatio[] = {1, 64, 1032, 1032, 1032, 1032, 1032, 1032, 1032, 1032};
static_assert(std::size(kMaxCompressionRatio) == std::size(kLinesPerChunk));

struct ExrClaims {
  int64_t width = 0, height = 0;
  int compression = -1;
  int64_t bytes_per_pixel = 0;  // all channels
  bool red = false, green = false, blue = false;
  size_t header_end = 0;  // where the offset table starts
};

// Text from the file (a name, or the library's message quoting one) as a
// message may show it: printable ASCII, at most `most` characters, so a
// hostile file's bytes never reach the terminal.
std::string printable(const std::string& text, size_t most) {
  std::string shown;
  for (char c : text.substr(0, most)) shown += c >= ' ' && c <= '~' ? c : '?';
  return text.size() > most ? shown + "..." : shown;
}
std::string shown_name(const std::string& name) { return "'" + printable(name, 40) + "'"; }

class HeaderReader {
 public:
  HeaderReader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(path_ + ": not a readable EXR: " + why);
  }
  // A zero-terminated string of 1 to 255 characters ("" at the end of a list).
  std::string text(size_t end) {
    const size_t zero = bytes_.find('\0', at_);
    if (zero == std::string::npos || zero >= end) fail("the header ends inside a name");
    if (zero - at_ > 255) fail("a name of more than 255 characters in the header");
    std::string s = bytes_.substr(at_, zero - at_);
    at_ = zero + 1;
    return s;
  }
  int32_t int32(size_t end) {
    if (at_ > end || end - at_ < 4) fail("the header ends inside a number");
    uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | uint8_t(bytes_[at_ + size_t(i)]);
    at_ += 4;
    return int32_t(v);
  }
  size_t at_ = 0;

 private:
  const std::string& bytes_;
  const std::string& path_;
};

void read_channels(HeaderReader& in, size_t end, ExrClaims& claims) {
  int count = 0;
  for (;;) {
    const std::string name = in.text(end);
    if (name.empty()) break;
    if (++count > kMaxExrChannels)
      in.fail("more than " + std::to_string(kMaxExrChannels) + " channels");
    const int32_t type = in.int32(end);
    in.at_ += 4;  // pLinear and three reserved bytes
    const int32_t x_sampling = in.int32(end), y_sampling = in.int32(end);
    if (type < 0 || type > 2) in.fail("channel " + shown_name(name) + " has an unknown pixel type");
    if (x_sampling != 1 || y_sampling != 1)
      in.fail("channel " + shown_name(name) + " is subsampled");
    claims.bytes_per_pixel += type == 1 ? 2 : 4;  // half, else uint or float
    claims.red |= name == "R";
    claims.green |= name == "G";
    claims.blue |= name == "B";
  }
  if (in.at_ != end) in.fail("the channel list does not fill its attribute");
}

ExrClaims read_claims(const std::string& bytes, const std::string& path) {
  HeaderReader in(bytes, path);
  if (bytes.size() < 8 || bytes.compare(0, 4, "\x76\x2f\x31\x01", 4) != 0)
    throw InputError(path + ": not an EXR image (it does not start with EXR's magic number)");
  const auto flags = uint8_t(bytes[5]);
  if (bytes[4] != 2 || bytes[6] != 0 || bytes[7] != 0 || (flags & ~0x1eu) != 0)
    in.fail("an EXR version other than 2");
  if (flags & 0x02) in.fail("a tiled EXR (tracelab reads scan-line files)");
  if (flags & 0x08) in.fail("a deep EXR (tracelab reads flat images)");
  if (flags & 0x10) in.fail("a multi-part EXR (tracelab reads one-part files)");
  ExrClaims claims;
  bool data_window = false;
  in.at_ = 8;
  for (;;) {
    const std::string name = in.text(bytes.size());
    if (name.empty()) break;
    const std::string type = in.text(bytes.size());
    const int32_t size = in.int32(bytes.size());
    if (size < 0 || size_t(size) > bytes.size() - in.at_)
      in.fail("attribute " + shown_name(name) + " claims " + std::to_string(size) +
              " bytes, past the end of the file");
    const size_t end = in.at_ + size_t(size);
    if (name == "dataWindow" && type == "box2i" && size == 16) {
      const int64_t x0 = in.int32(end), y0 = in.int32(end), x1 = in.int32(end), y1 = in.int32(end);
      claims.width = x1 - x0 + 1;
      claims.height = y1 - y0 + 1;
      data_window = true;
    } else if (name == "compression" && type == "compression" && size == 1) {
      claims.compression = uint8_t(bytes[in.at_]);
    } else if (name == "channels" && type == "chlist") {
      read_channels(in, end, claims);
    }
    in.at_ = end;
  }
  claims.header_end = in.at_;
  if (!data_window) in.fail("no dataWindow in the header");
  if (claims.width < 1 || claims.height < 1 || claims.width > kMaxImageEdge ||
      claims.height > kMaxImageEdge)
    throw InputError(path + ": EXR of " + std::to_string(claims.width) + "x" +
                     std::to_string(claims.height) + " pixels; each edge may be 1 to " +
                     std::to_string(kMaxImageEdge));
  if (claims.compression < 0 || claims.compression >= kCompressions)
    in.fail("no compression it knows in the header");
  if (!claims.red || !claims.green || !claims.blue) in.fail("it has no R, G and B channels");
  const int64_t lines = kLinesPerChunk[claims.compression];
  const int64_t chunks = (claims.height + lines - 1) / lines;
  if (int64_t(bytes.size() - claims.header_end) < chunks * 8)
    in.fail("the file ends inside its offset table");
  const double decoded = double(claims.width) * double(claims.height) * claims.bytes_per_pixel;
  if (decoded > double(bytes.size()) * kMaxCompressionRatio[claims.compression])
    in.fail("it claims " + std::to_string(claims.width) + "x" + std::to_string(claims.height) +
            " pixels, more than its " + std::to_string(bytes.size()) + " bytes can hold");
  return claims;
}

void limit_library_sizes() {
  // The library's own check, behind ours: it refuses larger headers itself.
  static std::once_flag once;
  std::call_once(once, [] {
    Imf::Header::setMaxImageSize(kMaxImageEdge, kMaxImageEdge);
    Imf::Header::setMaxTileSize(kMaxImageEdge, kMaxImageEdge);
  });
}

}  // namespace

std::string encode_exr(const FloatImage& image) {
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frame;
    auto* base = reinterpret_cast<char*>(const_cast<glm::vec3*>(image.rgb.data()));
    const size_t row = sizeof(glm::vec3) * size_t(image.width);
    int offset = 0;
    for (const char* name : {"R", "G", "B"}) {
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      frame.insert(name, Imf::Slice(Imf::FLOAT, base + offset, sizeof(glm::vec3), row));
      offset += int(sizeof(float));
    }
    MemoryOutput stream;
    {
      Imf::OutputFile file(stream, header);
      file.setFrameBuffer(frame);
      file.writePixels(image.height);
    }
    return stream.take();
  } catch (const std::exception& e) {
    throw OutputError("cannot encode a " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " EXR: " + e.what());
  }
}

void write_exr(const FloatImage& image, const std::string& path) {
  write_file_atomically(path, encode_exr(image), "EXR");
}

FloatImage decode_exr(const std::string& bytes, const std::string& path) {
  const ExrClaims claims = read_claims(bytes, path);
  limit_library_sizes();
  try {
    MemoryInput stream(bytes);
    Imf::InputFile file(stream);
    const Imath::Box2i window = file.header().dataWindow();
    const int64_t width = int64_t(window.max.x) - window.min.x + 1;
    const int64_t height = int64_t(window.max.y) - window.min.y + 1;
    if (width != claims.width || height != claims.height)
      throw std::runtime_error("the library read another size than the header's");
    FloatImage image{int(width), int(height)};
    Imf::FrameBuffer frame;
    auto* base = reinterpret_cast<char*>(image.rgb.data());
    const size_t row = sizeof(glm::vec3) * size_t(width);
    int offset = 0;
    for (const char* name : {"R", "G", "B"}) {
      frame.insert(name,
                   Imf::Slice::Make(Imf::FLOAT, base + offset, window, sizeof(glm::vec3), row));
      offset += int(sizeof(float));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path + ": not a readable EXR: " + printable(e.what(), 200));
  }
}

FloatImage read_exr(const std::string& path) {
  return decode_exr(read_regular_file(path, "EXR image", kMaxImageFileBytes), path);
}

}  // namespace tracer
