// Reading PLY (ply_loader.h): faces in file order with nothing welded,
// polygons split as OBJ faces, normals and colours, and the errors hostile
// files get ("FILE: what" or "FILE:LINE: what", never a crash or gigabytes).
#include "tracer/scene/ply_loader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/base/error.h"

namespace tracer {
namespace {

const std::string kHeader =
    "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
    "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";

void expect_error(const std::string& bytes, const std::string& what) {
  SCOPED_TRACE(bytes.substr(0, 200));
  const tests::TempDir dir;
  const std::string path = dir.write("hostile.ply", bytes);
  const std::string message = tests::load_error(path);
  EXPECT_NE(message.find(path), std::string::npos) << "'" << message << "' should name the file";
  EXPECT_NE(message.find(what), std::string::npos) << "'" << message << "' should say: " << what;
}

TEST(PlyLoader, KeepsFaceOrderAndSplitsQuadsAsObj) {
  const tests::TempDir dir;
  const auto scene = tests::load_scene(
      dir.write("quad.ply", kHeader + "0 0 0\n2 0 0\n2 1 0\n0 1 0\n5 5 5\n4 0 1 2 3\n3 4 0 1\n"));
  ASSERT_EQ(scene->triangle_count(), 3u);
  EXPECT_EQ(scene->positions.size(), 5u) << "no vertex welded or added";
  // The quad's shorter diagonal is 1-3 (both are equal: 1-3 wins, as OBJ).
  EXPECT_EQ(scene->vertex(0, 0), glm::vec3(0, 0, 0));
  EXPECT_EQ(scene->vertex(2, 0), glm::vec3(5, 5, 5)) << "the triangle after the quad";
  EXPECT_EQ(scene->triangles[0].normal[0], kNoNormal);
  EXPECT_EQ(scene->materials.size(), 1u);
}

TEST(PlyLoader, ReadsNormalsAndVertexColours) {
  const tests::TempDir dir;
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const auto scene = tests::load_scene(dir.write(
      "coloured.ply", header + "0 0 0 0 0 1 255 0 0\n1 0 0 0 0 1 255 0 0\n0 1 0 0 0 1 255 0 0\n"
                               "1 1 0 0 0 0 0 0 255\n3 0 1 2\n3 2 1 3\n"));
  ASSERT_EQ(scene->triangle_count(), 2u);
  EXPECT_NE(scene->triangles[0].normal[0], kNoNormal);
  EXPECT_EQ(scene->triangles[1].normal[0], kNoNormal) << "a zero normal leaves the triangle flat";
  EXPECT_EQ(scene->material_of(0).diffuse, glm::vec3(1, 0, 0));
  EXPECT_NEAR(scene->material_of(1).diffuse.z, 1.0f / 3.0f, 1e-6f) << "the corners' mean";
}

TEST(PlyLoader, RefusesHostileFiles) {
  expect_error("", "not a PLY file");
  expect_error("ply\nformat ascii 1.0\nelement vertex 3\n", "no 'end_header'");
  // "end_header" inside a comment is no end of the header: Assimp searched
  // past the file for one (found by the fuzzer, a hang).
  expect_error("ply\nformat ascii 1.0\ncomment see end_header\nelement vertex 3\n",
               "no 'end_header' line");
  expect_error("ply\nformat ascii 1.0\nelem\nend_header\n", ":3: 'elem' is no PLY header keyword");
  // 2^40 vertices claimed, a few bytes given: refused before Assimp allocates.
  std::string huge = kHeader;
  huge.replace(huge.find("vertex 5"), 8, "vertex 1099511627776");
  expect_error(huge + "0 0 0\n", "vertices; tracelab holds at most");
  std::string many = kHeader;
  many.replace(many.find("vertex 5"), 8, "vertex 50000000");
  expect_error(many + "0 0 0\n", "more than the");
  std::string binary = kHeader;
  binary.replace(binary.find("ascii"), 5, "binary_big_endian");
  expect_error(binary + std::string(20, '\0'), "more than the");
  expect_error(kHeader + "0 0 0\n1 0 0\n0 1 0\n0 0 0\n0 0 0\n3 0 1 2\n3 0 1 7\n",
               "vertex index 7 is out of range (5 vertices)");
  expect_error(kHeader + "0 0 0\nnan 0 0\n0 1 0\n0 0 0\n0 0 0\n3 0 1 2\n3 0 1 2\n",
               "NaN or infinite");
  expect_error(kHeader + "0 0 0\n1e13 0 0\n0 1 0\n0 0 0\n0 0 0\n3 0 1 2\n3 0 1 2\n",
               "beyond +-1e12");
  expect_error(kHeader + "0 0 0\n1 0 0\n0 1 0\n0 0 0\n0 0 0\n2 0 1\n3 0 1 2\n", "has 2 corners");
  std::string unknown = kHeader;
  unknown.replace(unknown.find("ascii"), 5, "binary_middle_endian");
  expect_error(unknown, ":2: unknown PLY format");
  std::string words;
  for (int v = 0; v < 5; ++v) words += "abc def ghi\n";
  expect_error(kHeader + words + "3 0 1 2\n3 0 1 2\n", ":10: vertex 0: 'abc' is no float");
}

// Inputs the fuzzer found on which Assimp allocated gigabytes: it sizes a
// list by its count before reading an item, reads an ASCII 'uchar' count
// into 32 bits, and a float whose digits overflow leaves its cursor in place
// so the next value re-reads them (ply_structure.h).
TEST(PlyLoader, RefusesListsLongerThanTheirLine) {
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n";
  expect_error(kHeader + vertices + "3111111111 0 1 2\n3 0 1 2\n",
               ":15: face 0: '3111111111' is no uchar");
  std::string int_count = kHeader;
  int_count.replace(int_count.find("list uchar"), 10, "list uint");
  expect_error(int_count + vertices + "3 0 1 2\n3111111111 0 1 2\n",
               ":16: face 1: a list of 3111111111 values, but the line holds 3 more");
  expect_error(kHeader + vertices + "3 0 1 2\n-3 0 1 2\n", "'-3' is no uchar");
  // A list inside the vertex element, after a float of 40 digits.
  const std::string overflow =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nproperty float n\nproperty list uchar int vertex_indices\nend_header\n"
      "0 1 0 " +
      std::string(40, '1') + " 0\n";
  expect_error(overflow, ":10: vertex 0: '1111111111111111111111111111111111111111' is no float");
  std::string binary = kHeader;
  binary.replace(binary.find("ascii"), 5, "binary_little_endian");
  binary.replace(binary.find("list uchar"), 10, "list uint");
  std::string body(5 * 12, '\0');
  body += std::string("\xff\xff\xff\xf0", 4) + std::string(12, '\0');
  expect_error(binary + body + body.substr(60), "face 0 has a list of 4043309055 items");
}

// A second 'ply' and 'format' inside a header made Assimp free memory it
// never allocated; a name of digits made it allocate 67 GB (both found by
// the fuzzer): the header must be PLY's grammar.
TEST(PlyLoader, RefusesHeadersOutsidePlyGrammar) {
  const std::string start = "ply\nformat binary_little_endian 1.0\n";
  const std::string vertex =
      "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n";
  expect_error(start + vertex + start + vertex + "end_header\n" + std::string(24, '\0'),
               ":7: 'ply' is no PLY header keyword");
  expect_error(start + vertex + "format ascii 1.0\nend_header\n", ":7: a second 'format' line");
  expect_error("ply\n" + vertex + "format ascii 1.0\nend_header\n",
               ":2: the header needs its 'format' line before 'element'");
  expect_error("ply\nformat ascii 2.0\n" + vertex + "end_header\n", ":2: a format line is");
  expect_error(start + "element 4444face 1\nend_header\n",
               ":3: element name '4444face' is no name");
  expect_error(start + vertex + "element vertex 1\nend_header\n", ":7: a second element 'vertex'");
  expect_error(start + vertex + "property float x\nend_header\n", ":7: a second property 'x'");
  expect_error(start + "\n" + vertex + "end_header\n", ":3: a blank line in the header");
}

// Assimp gets the 'vertex' and 'face' elements only: an element it did not
// know ("Vertex") made it read a face's count from the first vertex's bytes
// (25 GB, found by the fuzzer); other elements are ignored with a warning.
TEST(PlyLoader, ReadsVerticesAndFacesAndIgnoresOtherElements) {
  const std::string vertices =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string material = "element material 2\nproperty uchar red\n";
  for (const std::string format : {"ascii", "binary_little_endian"}) {
    SCOPED_TRACE(format);
    const bool ascii = format == "ascii";
    const std::string v = ascii ? std::string("0 0 0\n1 0 0\n0 1 0\n")
                                : std::string(
                                      "\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80?\0\0\0\0\0\0\0\0"
                                      "\0\0\0\0\0\0\x80?\0\0\0\0",
                                      36);
    const std::string m = ascii ? "7\n8\n" : "\x07\x08";
    const std::string f =
        ascii ? std::string("3 0 1 2\n") : std::string("\x03\0\0\0\0\x01\0\0\0\x02\0\0\0", 13);
    std::vector<std::string> warnings;
    const Scene scene =
        parse_ply("ply\nformat " + format + " 1.0\n" + vertices + material + faces +
                      "end_header\n" + v + m + f,
                  "extra.ply", [&](const std::string& w) { warnings.push_back(w); });
    ASSERT_EQ(scene.triangle_count(), 1u);
    EXPECT_EQ(scene.vertex(0, 1), glm::vec3(1, 0, 0));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("ignored the elements 'material'"), std::string::npos)
        << warnings[0];
  }
  std::string capital =
      "ply\nformat binary_little_endian 1.0\n" + vertices + faces + "end_header\n";
  capital.replace(capital.find("vertex 3"), 6, "Vertex");
  expect_error(capital + std::string("\0\0\x80\xbf", 4) + std::string(32, '\0') +
                   std::string("\x03\0\0\0\0\x01\0\0\0\x02\0\0\0", 13),
               "no 'vertex' element");
}

TEST(PlyLoader, RefusesAsciiDataThatAssimpWouldSplitOrSkip) {
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  const std::string faces = "3 0 1 2\n3 0 1 2\n";
  expect_error(kHeader + vertices + std::string("0 0\0 0\n", 7) + "1 1 1\n" + faces,
               ":13: vertex 3: byte 0x00 in an ASCII PLY's data");
  expect_error(kHeader + vertices + "0 0 0\r1 1 1\n" + faces, "byte 0x0d");
  expect_error(kHeader + vertices + "\n0 0 0\n1 1 1\n" + faces, ":13: vertex 3: a blank line");
  expect_error(kHeader + vertices + "0 0\n1 1 1\n" + faces, "the line has 2 values");
  expect_error(kHeader + vertices + "0 0 0\n1 1 1\n3 0 1 2\n",
               ":16: the file ends after 1 of the 2 face lines");
  expect_error(kHeader + vertices + "0 0 0\n1 1 1\n3 0 1 2\n3 0 1 9999999999\n",
               "'9999999999' is no int");
  std::string crlf = kHeader;
  crlf.replace(crlf.find("ascii"), 5, "binary_big_endian");
  for (size_t at = 0; (at = crlf.find('\n', at)) != std::string::npos; at += 2)
    crlf.insert(at, "\r");
  expect_error(crlf + std::string(200, '\0'), "Assimp needs '\\n'");
}

TEST(PlyLoader, ReadsWhatAssimpReadsWhole) {
  // Windows line ends, tabs, signs, exponents, "1." and ".5", values past
  // the last property: all read as Assimp does.
  const tests::TempDir dir;
  std::string header = kHeader;
  for (size_t at = 0; (at = header.find('\n', at)) != std::string::npos; at += 2)
    header.insert(at, "\r");
  const auto scene = tests::load_scene(dir.write(
      "lenient.ply", header + "0 0 0\r\n+1.\t0 0 extra\r\n.5 1e0 -0E+0\r\n0 0 1\r\n1 1 1\r\n"
                              "3 0 1 2\r\n3 +0 3 4\r\n"));
  ASSERT_EQ(scene->triangle_count(), 2u);
  EXPECT_EQ(scene->vertex(0, 1), glm::vec3(1, 0, 0));
  EXPECT_EQ(scene->vertex(0, 2), glm::vec3(0.5f, 1, 0));
}

}  // namespace
}  // namespace tracer
