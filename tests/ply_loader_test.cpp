// Reading PLY (ply_loader.h): faces in file order with nothing welded,
// polygons split as OBJ faces, normals and colours, and the errors hostile
// files get ("FILE: what" or "FILE:LINE: what", never a crash or gigabytes).
#include "tracer/scene/ply_loader.h"

#include <gtest/gtest.h>

#include <string>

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
  expect_error(kHeader + words + "3 0 1 2\n3 0 1 2\n", "unreadable PLY");
}

}  // namespace
}  // namespace tracer
