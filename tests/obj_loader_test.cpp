// Loading OBJ + MTL (obj_loader.h): the bundled scenes, the errors a broken
// file gives ("FILE:LINE: what"), the warnings a missing MTL or material
// gives, and triangle ids in file order.
#include "tracer/scene/obj_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <set>
#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/base/error.h"
#include "tracer/scene/material.h"

namespace tracer {
namespace {

// Writes a three-vertex OBJ followed by `tail`, returns load_obj's error,
// which must start with "FILE:LINE: ".
void expect_error(const std::string& tail, int line, const std::string& what) {
  SCOPED_TRACE(tail);
  const tests::TempDir dir;
  const std::string path =
      dir.write("broken.obj", "# broken on purpose\nv 0 0 0\nv 1 0 0\nv 0 1 0\n" + tail);
  const std::string message = tests::load_error(path);
  EXPECT_EQ(message.rfind(path + ":" + std::to_string(line) + ": ", 0), 0u)
      << "'" << message << "' should start with the file and line";
  EXPECT_NE(message.find(what), std::string::npos) << "'" << message << "' should say: " << what;
}

void expect_default_material(const Material& material) {
  const Material expected = default_material();
  EXPECT_EQ(material.name, expected.name);
  EXPECT_EQ(material.kind, expected.kind);
  EXPECT_EQ(material.diffuse, expected.diffuse);
  EXPECT_EQ(material.specular, expected.specular);
  EXPECT_EQ(material.emission, expected.emission);
}

TEST(ObjLoader, LoadsDefaultScene) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  EXPECT_GT(scene->triangle_count(), 1000u);
  bool mirror = false, dielectric = false, emissive = false;
  for (const Material& m : scene->materials) {
    mirror = mirror || m.kind == MaterialKind::mirror;
    dielectric = dielectric || m.kind == MaterialKind::dielectric;
    emissive = emissive || m.is_emissive();
  }
  EXPECT_TRUE(mirror);
  EXPECT_TRUE(dielectric);
  EXPECT_TRUE(emissive);
  EXPECT_TRUE(scene->has_secondary_rays());
  EXPECT_FALSE(scene->normals.empty());
  size_t smooth = 0;
  for (const TriangleIndices& tri : scene->triangles) smooth += tri.normal[0] != kNoNormal;
  EXPECT_GT(smooth, 0u) << "the spheres have vn normals";
  EXPECT_NO_THROW(scene->validate());
}

TEST(ObjLoader, TriangulatesQuadsAndPentagons) {
  const auto scene = tests::load_scene(tests::scene_path("tests/quads.obj"));
  ASSERT_EQ(scene->triangle_count(), 5u);
  // The fan covers each polygon exactly once, keeping its winding (+z).
  float area = 0.0f;
  for (uint32_t id = 0; id < 5; ++id) {
    const glm::vec3 n = glm::cross(scene->vertex(id, 1) - scene->vertex(id, 0),
                                   scene->vertex(id, 2) - scene->vertex(id, 0));
    EXPECT_GT(n.z, 0.0f) << "triangle " << id << " flipped";
    area += 0.5f * glm::length(n);
  }
  // The unit quad plus the regular pentagon of circumradius 0.5 in the file.
  const float pentagon = 2.5f * 0.25f * std::sin(2.0f * 3.14159265f / 5.0f);
  EXPECT_NEAR(area, 1.0f + pentagon, 1e-4f);
}

// tinyobjloader stores a face's corner count in an unsigned char: a face of
// 300 corners came back as 44 (42 triangles, no error), and the faces after
// it read the wrong corners.
TEST(ObjLoader, FacesOfMoreThan255CornersKeepEveryCorner) {
  const tests::TempDir dir;
  // 100,000 corners written with 6 decimals: convex up to the rounding.
  for (const int corners : {255, 256, 300, 1000, 100000}) {
    SCOPED_TRACE(corners);
    std::string text;
    for (int i = 0; i < corners; ++i)
      text += "v " + std::to_string(std::cos(i * 6.283185307 / corners)) + " " +
              std::to_string(std::sin(i * 6.283185307 / corners)) + " 0\n";
    text += "v 5 0 1\nv 6 0 1\nv 5 1 1\nf";
    for (int i = 1; i <= corners; ++i) text += " " + std::to_string(i);
    text += "\nf -3 -2 -1\n";  // the face after it: its own three corners
    const auto loaded = tests::load_with_warnings(dir.write("polygon.obj", text));
    const Scene& scene = loaded.scene;
    ASSERT_EQ(scene.triangle_count(), size_t(corners - 2 + 1));
    const uint32_t last = uint32_t(corners - 2);
    EXPECT_EQ(scene.vertex(last, 0), glm::vec3(5, 0, 1));
    EXPECT_EQ(scene.vertex(last, 1), glm::vec3(6, 0, 1));
    EXPECT_EQ(scene.vertex(last, 2), glm::vec3(5, 1, 1));
  }
  // Concave and past the ear-clipping limit: refused at its line, not cut short.
  std::string star;
  for (int i = 0; i < 300; ++i) {
    const double r = i % 2 ? 1.5 : 1.0;
    star += "v " + std::to_string(r * std::cos(i * 6.283185307 / 300)) + " " +
            std::to_string(r * std::sin(i * 6.283185307 / 300)) + " 0\n";
  }
  star += "f";
  for (int i = 1; i <= 300; ++i) star += " " + std::to_string(i);
  const std::string path = dir.write("star.obj", star + "\n");
  EXPECT_NE(tests::load_error(path).find(path + ":301: a concave face of 300 vertices"),
            std::string::npos);
}

TEST(ObjLoader, LoadsCrlfBoxWithMaterials) {
  const auto scene = tests::load_scene(tests::scene_path("tests/crlf_box.obj"));
  ASSERT_EQ(scene->triangle_count(), 3u);
  // The floor (ids 0, 1) has no usemtl: the default grey.
  expect_default_material(scene->material_of(0));
  expect_default_material(scene->material_of(1));
  const Material& red = scene->material_of(2);
  EXPECT_EQ(red.name, "red");
  EXPECT_FLOAT_EQ(red.diffuse.x, 0.8f);
  EXPECT_FLOAT_EQ(red.diffuse.y, 0.1f);
  EXPECT_FLOAT_EQ(red.diffuse.z, 0.1f);
  EXPECT_EQ(red.kind, MaterialKind::diffuse);
  // No stray '\r' in the numbers: the red triangle's apex is (0, 1, 0).
  EXPECT_EQ(scene->vertex(2, 2), glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST(ObjLoader, FileWithNoTriangleIsAnError) {
  const std::string path = tests::scene_path("tests/empty.obj");
  try {
    tests::load_scene(path);
    FAIL() << "an empty file loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "no triangles in " + path);
  }
}

TEST(ObjLoader, MissingFile) {
  const tests::TempDir dir;
  const std::string path = dir.file("nothing-here.obj");
  const std::string message = tests::load_error(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("no such file"), std::string::npos) << message;
}

TEST(ObjLoader, MalformedVertexLine) { expect_error("v 1 2\n", 5, "malformed 'v' line"); }

TEST(ObjLoader, VertexNotANumber) { expect_error("v 1 x 2\n", 5, "is not a number"); }

TEST(ObjLoader, NaNVertex) { expect_error("v nan 0 0\n", 5, "NaN or infinite"); }

TEST(ObjLoader, InfiniteVertex) {
  expect_error("v 0 inf 0\n", 5, "NaN or infinite");
  expect_error("v 0 0 -infinity\n", 5, "NaN or infinite");
  expect_error("v 1e39 0 0\n", 5, "NaN or infinite");  // overflows a float
}

TEST(ObjLoader, NaNNormal) { expect_error("vn 0 nan 1\n", 5, "NaN or infinite"); }

TEST(ObjLoader, FaceIndexOutOfRange) {
  expect_error("f 1 2 9\n", 5, "out of range");
  // Reported on the face's line even when more lines follow.
  expect_error("f 1 2 9\nv 1 1 1\n# the end\n", 5, "out of range");
}

TEST(ObjLoader, NegativeFaceIndexOutOfRange) { expect_error("f -5 -1 -2\n", 5, "out of range"); }

TEST(ObjLoader, FaceWithTwoVertices) { expect_error("f 1 2\n", 5, "at least 3 vertices"); }

TEST(ObjLoader, FaceIndexZero) { expect_error("f 0 1 2\n", 5, "malformed face vertex"); }

TEST(ObjLoader, NormalIndexOutOfRange) {
  expect_error("vn 0 0 1\nf 1//1 2//1 3//4\n", 6, "out of range");
}

TEST(ObjLoader, NegativeIndicesResolve) {
  const tests::TempDir dir;
  const std::string path = dir.write("relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
  const tests::LoadedScene loaded = tests::load_with_warnings(path);
  ASSERT_EQ(loaded.scene.triangle_count(), 1u);
  EXPECT_EQ(loaded.scene.vertex(0, 1), glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(ObjLoader, MissingMtlWarnsAndUsesDefault) {
  const tests::TempDir dir;
  const std::string path = dir.write(
      "no_mtl.obj", "mtllib not_there.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  tests::LoadedScene loaded;
  ASSERT_NO_THROW(loaded = tests::load_with_warnings(path));
  ASSERT_EQ(loaded.scene.triangle_count(), 1u);
  expect_default_material(loaded.scene.material_of(0));
  bool named = false;
  for (const std::string& warning : loaded.warnings)
    named = named || warning.find("not_there.mtl") != std::string::npos;
  EXPECT_TRUE(named) << "no warning names not_there.mtl (" << loaded.warnings.size()
                     << " warnings)";
}

TEST(ObjLoader, UnknownMaterialWarnsAndUsesDefault) {
  const tests::TempDir dir;
  dir.write("known.mtl", "newmtl red\nKd 1 0 0\n");
  const std::string path = dir.write(
      "unknown.obj",
      "mtllib known.mtl\nusemtl blue\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl red\nf 1 3 2\n");
  const tests::LoadedScene loaded = tests::load_with_warnings(path);
  ASSERT_EQ(loaded.scene.triangle_count(), 2u);
  expect_default_material(loaded.scene.material_of(0));
  EXPECT_EQ(loaded.scene.material_of(1).name, "red");
  bool named = false;
  for (const std::string& warning : loaded.warnings)
    named = named || warning.find("blue") != std::string::npos;
  EXPECT_TRUE(named) << "no warning names the material 'blue'";
}

// Triangle ids are the order of the faces in the file; shapes come in file
// order, each listing its ids increasing.
TEST(ObjLoader, TriangleIdsFollowFileOrder) {
  const tests::TempDir dir;
  dir.write("two.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n");
  std::string obj = "mtllib two.mtl\n";
  obj += "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nv 2 1 0\n";
  obj += "v 4 0 0\nv 5 0 0\nv 5 1 0\nv 4 1 0\nv 6 0 0\nv 7 0 1\n";
  // Faces listed as (first vertex, group, material); a quad makes two triangles.
  obj += "g first\nusemtl a\nf 1 2 3\nf 4 5 6\n";
  obj += "g second\nf 7 8 9 10\nusemtl b\nf 2 4 6\n";
  obj += "g third\nusemtl a\nf 11 12 1\n";
  const std::string path = dir.write("order.obj", obj);
  const tests::LoadedScene loaded = tests::load_with_warnings(path);
  EXPECT_TRUE(loaded.warnings.empty());
  const Scene& scene = loaded.scene;
  ASSERT_EQ(scene.triangle_count(), 6u);
  // Each triangle's corners come from its face; the quad (face 2) gives two.
  const std::set<uint32_t> faces[] = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8, 9}, {1, 3, 5}, {10, 11, 0}};
  const int face_of[] = {0, 1, 2, 2, 3, 4};
  for (uint32_t id = 0; id < 6; ++id)
    for (uint32_t corner : scene.triangles[id].vertex)
      EXPECT_TRUE(faces[face_of[id]].count(corner)) << "triangle " << id << " corner " << corner;
  const char* const materials[] = {"a", "a", "a", "a", "b", "a"};
  for (uint32_t id = 0; id < 6; ++id) EXPECT_EQ(scene.material_of(id).name, materials[id]) << id;

  std::vector<uint32_t> concatenated;
  std::vector<std::string> names;
  for (const Shape& shape : scene.shapes) {
    names.push_back(shape.name);
    for (size_t i = 0; i < shape.triangles.size(); ++i) {
      if (i > 0) {
        EXPECT_LT(shape.triangles[i - 1], shape.triangles[i]) << shape.name;
      }
      EXPECT_EQ(scene.triangles[shape.triangles[i]].material, shape.material) << shape.name;
      concatenated.push_back(shape.triangles[i]);
    }
  }
  EXPECT_EQ(concatenated, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5})) << "shapes out of file order";
  EXPECT_EQ(names, (std::vector<std::string>{"first", "second", "second", "third"}));
  for (uint32_t s = 0; s < scene.shapes.size(); ++s)
    for (uint32_t id : scene.shapes[s].triangles) EXPECT_EQ(scene.triangles[id].shape, s);
}

}  // namespace
}  // namespace tracer
