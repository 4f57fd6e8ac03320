// EXR files (tracer/image/exr_image.h): a float image round-trips bit for
// bit, and hostile files (not EXR, cut short, lying about their size, with
// attributes past the end, kinds tracelab does not read, bytes flipped) are
// refused with a line naming the file, before the library allocates for
// them, and never crash.
#include "tracer/image/exr_image.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>

#include "tests/test_scenes.h"
#include "tracer/base/atomic_file.h"
#include "tracer/base/error.h"
#include "tracer/image/image_error.h"
#include "tracer/image/image_format.h"

namespace tracer {
namespace {

FloatImage awkward_image() {
  FloatImage image(7, 5);
  const float special[] = {0.0f,
                           -0.0f,
                           std::numeric_limits<float>::denorm_min(),
                           std::numeric_limits<float>::max(),
                           -std::numeric_limits<float>::infinity(),
                           std::numeric_limits<float>::quiet_NaN(),
                           1.0f / 3.0f};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      image.at(x, y) = glm::vec3(special[(x + y) % 7], float(x) * 0.1f - float(y) * 1e5f,
                                 std::bit_cast<float>(0x3f000001u + uint32_t(x * 131 + y)));
  return image;
}

bool same_bits(const FloatImage& a, const FloatImage& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(glm::vec3)) == 0;
}

// The message of the InputError decoding bytes throws ("" when none is thrown).
std::string refusal(const std::string& bytes) {
  try {
    decode_exr(bytes, "hostile.exr");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A scan-line EXR header: magic, version 2 with flags, attributes, end.
struct Attribute {
  std::string name, type, value;
};
std::string le32(int32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[size_t(i)] = char((uint32_t(v) >> (8 * i)) & 0xff);
  return s;
}
std::string box(int x0, int y0, int x1, int y1) {
  return le32(x0) + le32(y0) + le32(x1) + le32(y1);
}
// Channels of one pixel type (0 uint, 1 half, 2 float), not subsampled.
std::string channels(const std::vector<std::string>& names, int32_t type = 2) {
  std::string s;
  for (const std::string& n : names)
    s += n + '\0' + le32(type) + std::string(4, '\0') + le32(1) + le32(1);
  return s + '\0';
}
std::string header(const std::vector<Attribute>& attributes, uint8_t flags = 0) {
  std::string s = std::string("\x76\x2f\x31\x01", 4) + char(2) + char(flags) + '\0' + '\0';
  for (const Attribute& a : attributes)
    s += a.name + '\0' + a.type + '\0' + le32(int32_t(a.value.size())) + a.value;
  return s + '\0';
}
std::vector<Attribute> rgb_header(int width, int height) {
  return {{"channels", "chlist", channels({"B", "G", "R"})},
          {"compression", "compression", std::string(1, '\0')},
          {"dataWindow", "box2i", box(0, 0, width - 1, height - 1)},
          {"displayWindow", "box2i", box(0, 0, width - 1, height - 1)},
          {"lineOrder", "lineOrder", std::string(1, '\0')},
          {"pixelAspectRatio", "float", std::string("\0\0\x80\x3f", 4)},
          {"screenWindowCenter", "v2f", std::string(8, '\0')},
          {"screenWindowWidth", "float", std::string("\0\0\x80\x3f", 4)}};
}

TEST(ExrImage, RoundTripsBitForBit) {
  const tests::TempDir dir;
  const FloatImage image = awkward_image();
  write_exr(image, dir.file("a.exr"));
  EXPECT_TRUE(same_bits(read_exr(dir.file("a.exr")), image));
  EXPECT_TRUE(same_bits(read_float_image(dir.file("a.exr")), image)) << "by extension";
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.exr.partial")));
}

TEST(ExrImage, ZipCompressesAFlatImage) {
  FloatImage flat(256, 256);
  for (glm::vec3& p : flat.rgb) p = glm::vec3(0.5f);
  EXPECT_LT(encode_exr(flat).size(), flat.rgb.size() * sizeof(glm::vec3) / 20);
}

TEST(ExrImage, ExtensionPicksTheFormatInAnyCase) {
  EXPECT_EQ(image_format_of("a/b.EXR"), ImageFormat::exr);
  EXPECT_EQ(image_format_of("b.pfm"), ImageFormat::pfm);
  EXPECT_EQ(image_format_of("b.png"), ImageFormat::png);
  EXPECT_EQ(image_format_of("exr"), ImageFormat::png);
  EXPECT_EQ(image_format_of("dir.exr/frame"), ImageFormat::png);
}

TEST(ExrImage, CompareReadsExrAsItReadsPfm) {
  const tests::TempDir dir;
  FloatImage image(3, 2);
  for (size_t i = 0; i < image.rgb.size(); ++i)
    image.rgb[i] = glm::vec3(0.1f * float(i), 2.0f, -1.0f);
  write_exr(image, dir.file("a.exr"));
  write_pfm(image, dir.file("a.pfm"));
  const DisplayImage exr = load_display_image(dir.file("a.exr"));
  const DisplayImage pfm = load_display_image(dir.file("a.pfm"));
  EXPECT_EQ(exr.rgb, pfm.rgb);
  EXPECT_EQ(measure_error(exr, pfm).rmse, 0.0);
}

// Files from elsewhere store half floats: a 2x2 uncompressed file written
// by hand (offset table, then per scan line its y, its size and B, G, R).
TEST(ExrImage, ReadsHalfChannels) {
  std::vector<Attribute> h = rgb_header(2, 2);
  h[0].value = channels({"B", "G", "R"}, 1);
  std::string bytes = header(h);
  const std::string halves[] = {std::string("\x00\x34", 2), std::string("\x00\x38", 2)};  // .25, .5
  std::string lines[2];
  for (int y = 0; y < 2; ++y) {
    std::string data;
    for (int c = 0; c < 3; ++c) data += halves[0] + halves[1];
    lines[y] = le32(y) + le32(int32_t(data.size())) + data;
  }
  const int64_t first = int64_t(bytes.size()) + 16;
  for (int64_t offset : {first, first + int64_t(lines[0].size())})
    bytes += le32(int32_t(offset)) + le32(0);
  bytes += lines[0] + lines[1];
  const FloatImage image = decode_exr(bytes, "half.exr");
  ASSERT_EQ(image.width, 2);
  EXPECT_EQ(image.at(0, 1), glm::vec3(0.25f));
  EXPECT_EQ(image.at(1, 0), glm::vec3(0.5f));
}

TEST(ExrImage, NotAnExrNamesTheFile) {
  const tests::TempDir dir;
  const std::string png = dir.write("frame.exr", "\x89PNG\r\n\x1a\n0000");
  try {
    read_exr(png);
    FAIL() << "read a PNG as EXR";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame.exr"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not an EXR"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_exr(dir.write("empty.exr", "")), InputError);
  EXPECT_THROW(read_exr(dir.path().string()), InputError) << "a directory";
}

// Every prefix of a good file: the header cut anywhere, the offset table or
// the pixels cut short.
TEST(ExrImage, EveryTruncationIsRefused) {
  const std::string bytes = encode_exr(awkward_image());
  for (size_t length = 0; length < bytes.size(); ++length)
    EXPECT_NE(refusal(bytes.substr(0, length)), "") << "read " << length << " of " << bytes.size();
}

// Bytes flipped one at a time all over a small file: an image or a refusal.
TEST(ExrImage, FlippedBytesGiveAnImageOrARefusal) {
  const std::string bytes = encode_exr(awkward_image());
  for (size_t at = 0; at < bytes.size(); ++at) {
    std::string bad = bytes;
    bad[at] = char(bad[at] ^ 0x5a);
    try {
      const FloatImage image = decode_exr(bad, "flipped.exr");
      EXPECT_EQ(image.rgb.size(), size_t(image.width) * size_t(image.height));
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("flipped.exr"), std::string::npos) << e.what();
    }
  }
}

TEST(ExrImage, HugeDimensionsAreRefusedBeforeAllocating) {
  std::vector<Attribute> wide = rgb_header(1, 1);
  wide[2].value = box(0, 0, 99999, 0);
  EXPECT_NE(refusal(header(wide)).find("EXR of 100000x1 pixels; each edge may be 1 to 16384"),
            std::string::npos)
      << refusal(header(wide));
  std::vector<Attribute> overflow = rgb_header(1, 1);
  overflow[2].value = box(-2147483647 - 1, 0, 2147483647, 0);
  EXPECT_NE(refusal(header(overflow)).find("each edge may be"), std::string::npos);
  std::vector<Attribute> inverted = rgb_header(1, 1);
  inverted[2].value = box(5, 5, 0, 0);
  EXPECT_NE(refusal(header(inverted)).find("each edge may be"), std::string::npos);
  // Within the edge limit, but 16000 x 16000 x 12 bytes from a few hundred.
  std::string big = header(rgb_header(16000, 16000));
  big += std::string(16000 * 8, '\0');  // an offset table that is there
  EXPECT_NE(refusal(big).find("more than its"), std::string::npos) << refusal(big);
  // Uncompressed pixels are the file's bytes: 300 x 300 of float RGB needs
  // a megabyte, not a few kilobytes.
  std::string raw = header(rgb_header(300, 300)) + std::string(300 * 8 + 4096, '\0');
  EXPECT_NE(refusal(raw).find("more than its"), std::string::npos) << refusal(raw);
}

TEST(ExrImage, LyingHeadersAreRefused) {
  // An attribute claiming a gigabyte in a file of a hundred bytes.
  std::string liar = header({{"comments", "string", ""}});
  liar.replace(liar.size() - 5, 4, le32(1 << 30));
  EXPECT_NE(refusal(liar).find("past the end of the file"), std::string::npos) << refusal(liar);
  // No offset table behind the header.
  EXPECT_NE(refusal(header(rgb_header(4, 4))).find("offset table"), std::string::npos);
  // A channel list without R, G and B; too many channels; a subsampled one.
  std::vector<Attribute> grey = rgb_header(2, 2);
  grey[0].value = channels({"Y"});
  EXPECT_NE(refusal(header(grey) + std::string(64, '\0')).find("no R, G and B"), std::string::npos);
  std::vector<std::string> many;
  for (int i = 0; i < kMaxExrChannels + 1; ++i) many.push_back("c" + std::to_string(i));
  std::vector<Attribute> crowded = rgb_header(2, 2);
  crowded[0].value = channels(many);
  EXPECT_NE(refusal(header(crowded)).find("more than 64 channels"), std::string::npos);
  // A name that never ends.
  EXPECT_NE(refusal(std::string("\x76\x2f\x31\x01\x02\0\0\0channels", 16)).find("inside a name"),
            std::string::npos);
}

TEST(ExrImage, KindsTracelabDoesNotReadAreNamed) {
  const std::vector<Attribute> h = rgb_header(2, 2);
  EXPECT_NE(refusal(header(h, 0x02)).find("tiled"), std::string::npos);
  EXPECT_NE(refusal(header(h, 0x08)).find("deep"), std::string::npos);
  EXPECT_NE(refusal(header(h, 0x10)).find("multi-part"), std::string::npos);
  std::string v3 = header(h);
  v3[4] = 3;
  EXPECT_NE(refusal(v3).find("version"), std::string::npos);
}

TEST(ExrImage, WritingKeepsTheOldFileOnFailure) {
  const tests::TempDir dir;
  const std::string path = dir.file("keep.exr");
  write_exr(awkward_image(), path);
  fail_next_atomic_write_at(WriteStep::write);
  FloatImage other(2, 2);
  EXPECT_THROW(write_exr(other, path), OutputError);
  EXPECT_TRUE(same_bits(read_exr(path), awkward_image()));
  EXPECT_THROW(write_exr(other, dir.path().string()), OutputError) << "a directory";
}

}  // namespace
}  // namespace tracer
