// The same scene in every format gives the same image: each bundled scene
// and a few shared meshes are written as glTF (.gltf + .bin, .glb) and PLY
// (ASCII, binary little- and big-endian) by scripts/write_scene_formats.py,
// at test time, and every exact stage must render each of them bit for bit
// as it renders the OBJ.
//
// glTF carries tracelab's materials, so it is compared with the OBJ as it
// is. PLY carries no materials (only faces, normals and colours), so it is
// compared with the OBJ's geometry under the default material: the honest
// claim is "the same triangles, ids and normals", not "the same picture".
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

struct FormatScene {
  const char* name;  // for the test's name ("CornellBoxWater", which CI's sanitizer run skips)
  bool shared;       // in the shared collection, else under scenes/
  const char* file;
};

const FormatScene kScenes[] = {
    {"default", false, "default.obj"},
    {"cube", false, "tests/cube.obj"},
    {"quads", false, "tests/quads.obj"},
    {"one_triangle", false, "tests/one_triangle.obj"},
    {"sphere", false, "tests/sphere.obj"},
    {"crlf_box", false, "tests/crlf_box.obj"},
    {"CornellBoxOriginal", true, "CornellBox-Original.obj"},
    {"CornellBoxSphere", true, "CornellBox-Sphere.obj"},
    {"CornellBoxWater", true, "CornellBox-Water.obj"},
    {"suzanne", true, "suzanne.obj"},
    {"spot", true, "spot.obj"},
};

// The OBJ's geometry with every triangle in the default material: what a PLY
// of it must give.
std::shared_ptr<const Scene> geometry_only(const Scene& scene) {
  auto plain = std::make_shared<Scene>(scene);
  plain->materials = {default_material()};
  for (TriangleIndices& tri : plain->triangles) tri.material = 0;
  for (Shape& shape : plain->shapes) shape.material = 0;
  return plain;
}

// Same triangle ids, corner positions (bitwise) and normals, and materials.
void expect_same_triangles(const Scene& expected, const Scene& actual, const std::string& what) {
  ASSERT_EQ(expected.triangle_count(), actual.triangle_count()) << what;
  size_t reported = 0;
  for (uint32_t id = 0; id < expected.triangle_count() && reported < 5; ++id) {
    for (int c = 0; c < 3; ++c) {
      const glm::vec3 a = expected.vertex(id, c), b = actual.vertex(id, c);
      const uint32_t an = expected.triangles[id].normal[c], bn = actual.triangles[id].normal[c];
      const bool same_normal =
          (an == kNoNormal) == (bn == kNoNormal) &&
          (an == kNoNormal ||
           std::memcmp(&expected.normals[an], &actual.normals[bn], sizeof(glm::vec3)) == 0);
      if (std::memcmp(&a, &b, sizeof a) != 0 || !same_normal) {
        ADD_FAILURE() << what << ": triangle " << id << " corner " << c << " differs";
        ++reported;
      }
    }
    const Material& ma = expected.material_of(id);
    const Material& mb = actual.material_of(id);
    if (ma.kind != mb.kind || ma.diffuse != mb.diffuse || ma.emission != mb.emission ||
        (ma.kind == MaterialKind::mirror && ma.specular != mb.specular) ||
        (ma.kind == MaterialKind::dielectric && ma.index_of_refraction != mb.index_of_refraction)) {
      ADD_FAILURE() << what << ": triangle " << id << "'s material differs";
      ++reported;
    }
  }
}

void PrintTo(const FormatScene& scene, std::ostream* out) { *out << scene.file; }

class SceneFormats : public testing::TestWithParam<FormatScene> {};

TEST_P(SceneFormats, EveryFormatRendersAsTheObj) {
  const FormatScene& param = GetParam();
  const std::string obj =
      param.shared ? tests::shared_scene_path(param.file) : tests::scene_path(param.file);
  if (param.shared && !tests::shared_scene_exists(param.file))
    GTEST_SKIP() << obj << " is absent (the shared scenes)";
  const tests::TempDir dir;
  const std::string command = std::string(TRACELAB_PYTHON) + " " + TRACELAB_SOURCE_DIR +
                              "/scripts/write_scene_formats.py '" + obj + "' '" +
                              dir.path().string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  const auto reference = tests::load_scene(obj);
  const auto reference_geometry = geometry_only(*reference);
  std::string stem = param.file;
  stem = stem.substr(stem.rfind('/') + 1);
  stem = stem.substr(0, stem.size() - 4);
  struct Written {
    std::string file;
    bool has_materials;
    std::shared_ptr<const Scene> scene;
  };
  std::vector<Written> written = {{stem + ".gltf", true, nullptr},
                                  {stem + ".glb", true, nullptr},
                                  {stem + "-ascii.ply", false, nullptr},
                                  {stem + "-le.ply", false, nullptr},
                                  {stem + "-be.ply", false, nullptr}};
  for (Written& w : written) {
    w.scene = tests::load_scene(dir.file(w.file));
    expect_same_triangles(w.has_materials ? *reference : *reference_geometry, *w.scene, w.file);
  }
  if (HasFailure()) return;

  RenderSettings settings;
  settings.width = 40;
  settings.height = 30;
  settings.threads = 2;
  for (const StagePreset& stage : stage_presets()) {
    if (!find_accel(stage.accel)->exact) continue;
    settings.accel = stage.accel;
    settings.scheduler = stage.scheduler;
    const Image obj_image = tests::render_image(reference, settings);
    const Image geometry_image = tests::render_image(reference_geometry, settings);
    for (const Written& w : written) {
      const Image image = tests::render_image(w.scene, settings);
      const Image& expected = w.has_materials ? obj_image : geometry_image;
      EXPECT_TRUE(image == expected)
          << w.file << " renders " << count_differing_pixels(image, expected)
          << " pixels differently from " << obj << " with stage " << stage.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(, SceneFormats, testing::ValuesIn(kScenes),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tracer
