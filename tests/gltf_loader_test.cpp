// Reading glTF 2.0 (gltf_loader.h): node transforms, triangle order,
// materials, the file's camera and point lights, one warning per ignored
// feature, and the errors hostile files get ("FILE: what", never a crash).
#include "tracer/scene/gltf_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/base/error.h"

namespace tracer {
namespace {

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 2]));
    out += digits[n >> 18 & 63];
    out += digits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

std::string floats(const std::vector<float>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * 4);
}

// Two triangles (indices 0 1 2, 2 1 3) over four vertices, in one buffer:
// positions at 0, indices (uint16) at 48.
std::string two_triangles(const std::vector<float>& positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1,
                                                                 0},
                          const std::string& nodes = R"([{"mesh": 0}])",
                          const std::string& extra = "", int index_count = 6,
                          uint16_t last_index = 3) {
  std::string buffer = floats(positions);
  const uint16_t indices[6] = {0, 1, 2, 2, 1, last_index};
  buffer.append(reinterpret_cast<const char*>(indices), sizeof indices);
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": )" +
         nodes + R"(,
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5123, "count": )" +
         std::to_string(index_count) + R"(, "type": "SCALAR"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                    {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
    "buffers": [{"byteLength": 60, "uri": "data:application/octet-stream;base64,)" +
         base64(buffer) + R"("}])" + extra + "}";
}

void expect_error(const std::string& name, const std::string& bytes, const std::string& what) {
  SCOPED_TRACE(name);
  const tests::TempDir dir;
  const std::string path = dir.write(name, bytes);
  const std::string message = tests::load_error(path);
  EXPECT_NE(message.find(path), std::string::npos) << "'" << message << "' should name the file";
  EXPECT_NE(message.find(what), std::string::npos) << "'" << message << "' should say: " << what;
}

TEST(GltfLoader, KeepsTriangleOrderAndPlacesNodes) {
  const tests::TempDir dir;
  const auto scene = tests::load_scene(dir.write(
      "two.gltf",
      two_triangles(
          {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0},
          R"([{"children": [1]}, {"mesh": 0, "translation": [10, 0, 0], "scale": [2, 2, 2]}])")));
  ASSERT_EQ(scene->triangle_count(), 2u);
  EXPECT_EQ(scene->vertex(0, 0), glm::vec3(10, 0, 0));
  EXPECT_EQ(scene->vertex(0, 1), glm::vec3(12, 0, 0));
  EXPECT_EQ(scene->vertex(1, 0), glm::vec3(10, 2, 0)) << "the second triangle starts at vertex 2";
  EXPECT_EQ(scene->vertex(1, 2), glm::vec3(12, 2, 0));
  EXPECT_FALSE(scene->camera);
  EXPECT_TRUE(scene->lights.empty());
}

TEST(GltfLoader, AMirroringTransformKeepsTheWindingFacingOut) {
  const tests::TempDir dir;
  const auto scene = tests::load_scene(
      dir.write("mirrored.gltf", two_triangles({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0},
                                               R"([{"mesh": 0, "scale": [-1, 1, 1]}])")));
  const glm::vec3 n = glm::cross(scene->vertex(0, 1) - scene->vertex(0, 0),
                                 scene->vertex(0, 2) - scene->vertex(0, 0));
  EXPECT_GT(n.z, 0.0f) << "counter-clockwise seen from +z, as before the mirroring";
}

TEST(GltfLoader, ReadsMaterialsCameraAndPointLights) {
  const tests::TempDir dir;
  const std::string extra = R"(,
    "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_transmission", "KHR_materials_ior",
                       "KHR_materials_emissive_strength", "EXT_unknown_thing"],
    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}}],
    "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 2.5},
                                                      {"type": "spot", "spot": {}}]}},
    "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.25, 0.5, 0.75, 1],
                     "metallicFactor": 1, "roughnessFactor": 0,
                     "baseColorTexture": {"index": 0}},
                   "emissiveFactor": [1, 0.5, 0],
                   "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}},
                  {"extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
                                  "KHR_materials_ior": {"ior": 1.33}}}])";
  std::string gltf = two_triangles(
      {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0},
      R"([{"children": [1, 2, 3, 4]}, {"mesh": 0}, {"camera": 0, "translation": [0.5, 0.5, 5]},
          {"translation": [0, 3, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}},
          {"extensions": {"KHR_lights_punctual": {"light": 1}}}])",
      extra);
  // Two primitives of the same mesh, one per material, both with the texture.
  const std::string primitive = R"({"attributes": {"POSITION": 0}, "indices": 1})";
  gltf.replace(gltf.find(primitive), primitive.size(),
               R"({"attributes": {"POSITION": 0, "TEXCOORD_0": 0}, "indices": 1, "material": 0},
                  {"attributes": {"POSITION": 0, "TEXCOORD_0": 0}, "indices": 1, "material": 1})");
  const tests::LoadedScene loaded = tests::load_with_warnings(dir.write("lit.gltf", gltf));
  const Scene& scene = loaded.scene;
  ASSERT_EQ(scene.triangle_count(), 4u);
  const Material& mirror = scene.material_of(0);
  EXPECT_EQ(mirror.kind, MaterialKind::mirror);
  EXPECT_EQ(mirror.diffuse, glm::vec3(0.25f, 0.5f, 0.75f));
  EXPECT_EQ(mirror.specular, glm::vec3(0.25f, 0.5f, 0.75f)) << "a metal reflects its base colour";
  EXPECT_EQ(mirror.emission, glm::vec3(4.0f, 2.0f, 0.0f));
  const Material& glass = scene.material_of(2);
  EXPECT_EQ(glass.kind, MaterialKind::dielectric);
  EXPECT_FLOAT_EQ(glass.index_of_refraction, 1.33f);
  EXPECT_EQ(glass.diffuse, glm::vec3(1.0f)) << "glTF's default base colour";

  ASSERT_TRUE(scene.camera);
  EXPECT_EQ(scene.camera->eye, glm::vec3(0.5f, 0.5f, 5.0f));
  EXPECT_NEAR(scene.camera->target.x, 0.5f, 1e-6f);
  EXPECT_LT(scene.camera->target.z, 5.0f) << "glTF cameras look along -z";
  EXPECT_NEAR(scene.camera->vertical_fov_degrees, 0.5f * 180.0f / 3.14159265f, 1e-4f);
  ASSERT_EQ(scene.lights.size(), 1u) << "the spot light is ignored";
  EXPECT_EQ(scene.lights[0].position, glm::vec3(0, 3, 0));
  EXPECT_EQ(scene.lights[0].intensity, 2.5f);

  // One warning per ignored feature, not per primitive.
  const auto count = [&](const std::string& word) {
    int n = 0;
    for (const std::string& w : loaded.warnings) n += w.find(word) != std::string::npos;
    return n;
  };
  EXPECT_EQ(count("textures"), 1);
  EXPECT_EQ(count("TEXCOORD_0"), 1);
  EXPECT_EQ(count("EXT_unknown_thing"), 1);
  EXPECT_EQ(count("spot lights"), 1);
  for (const std::string& w : loaded.warnings) EXPECT_EQ(w.find(dir.file("lit.gltf")), 0u) << w;
}

TEST(GltfLoader, RefusesHostileFiles) {
  // A GLB whose JSON chunk claims 4 GB.
  std::string glb("glTF\2\0\0\0\0\0\0\0\xff\xff\xff\xffJSON{}  ", 24);
  const uint32_t length = uint32_t(glb.size());
  std::memcpy(&glb[8], &length, 4);
  expect_error("huge_chunk.glb", glb, "claims 4294967295 bytes");
  expect_error("short.glb", std::string("glTF\2\0\0\0", 8), "20-byte header");
  expect_error("empty.gltf", "", "unreadable glTF");
  expect_error("garbage.gltf", std::string("\x01\x02\x03 not json", 13), "unreadable glTF");
  expect_error("no_triangles.gltf", R"({"asset": {"version": "2.0"}})", "no triangles");
  expect_error("index.gltf",
               two_triangles({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, R"([{"mesh": 0}])", "", 6, 9),
               "index 9 is out of range (4 vertices)");
  expect_error(
      "count.gltf",
      two_triangles({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, R"([{"mesh": 0}])", "", 2000000000),
      "do not fit its buffer view");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  expect_error("nan.gltf", two_triangles({0, 0, 0, nan, 0, 0, 0, 1, 0, 1, 1, 0}),
               "vertex 1 has coordinate nan, NaN or infinite");
  expect_error("huge.gltf", two_triangles({0, 0, 0, 1e13f, 0, 0, 0, 1, 0, 1, 1, 0}),
               "beyond +-1e12");
  expect_error("cycle.gltf",
               two_triangles({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0},
                             R"([{"mesh": 0, "children": [1]}, {"children": [0]}])"),
               "reached twice");
  expect_error("draco.gltf",
               two_triangles({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, R"([{"mesh": 0}])",
                             R"(, "extensionsRequired": ["KHR_draco_mesh_compression"])"),
               "requires extension KHR_draco_mesh_compression");
  expect_error("scale.gltf",
               two_triangles({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0},
                             R"([{"mesh": 0, "scale": [1e30, 1, 1]}])"),
               "beyond +-1e12");
}

TEST(GltfLoader, RefusesAMissingExternalBufferByName) {
  const tests::TempDir dir;
  std::string gltf = two_triangles();
  const size_t uri = gltf.find("data:");
  gltf.replace(uri, gltf.find('"', uri) - uri, "missing.bin");
  const std::string message = tests::load_error(dir.write("external.gltf", gltf));
  EXPECT_NE(message.find("missing.bin"), std::string::npos) << message;
}

}  // namespace
}  // namespace tracer
