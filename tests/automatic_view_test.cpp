// The automatic camera and default light (tracer/scene/automatic_view.h):
// every scene's first frame shows lit, shaded surfaces, and the Cornell
// boxes (with emitters, open on +z) keep the camera and light they had.
#include "tracer/scene/automatic_view.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/geometry/camera.h"
#include "tracer/render/renderer.h"

namespace tracer {
namespace {

// Six walls of a w x h x d room, wound to face its inside.
Scene make_room(float w, float h, float d) {
  const glm::vec3 c[8] = {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0},
                          {0, 0, d}, {w, 0, d}, {w, h, d}, {0, h, d}};
  // Each face as a quad whose corners turn counter-clockwise seen from inside.
  const int faces[6][4] = {{0, 1, 2, 3}, {5, 4, 7, 6}, {4, 0, 3, 7},
                           {1, 5, 6, 2}, {4, 5, 1, 0}, {3, 2, 6, 7}};
  std::vector<glm::vec3> corners;
  for (const auto& f : faces)
    for (int t : {0, 2}) {
      corners.push_back(c[f[0]]);
      corners.push_back(c[f[t == 0 ? 1 : 2]]);
      corners.push_back(c[f[t == 0 ? 2 : 3]]);
    }
  // A scrap outside it moves the box's centre off the walls' diagonals,
  // where a ray could slip between two triangles of a wall.
  for (const glm::vec3& p :
       {glm::vec3(-1, 0, -1), glm::vec3(-1, 0, -0.5f), glm::vec3(-0.5f, 0, -1)})
    corners.push_back(p);
  return make_triangle_scene(corners, "room");
}

TEST(AutomaticView, RoomWoundInwardIsAnInteriorSeenFromInside) {
  const Scene room = make_room(8.0f, 3.0f, 4.0f);
  const AutomaticView view = automatic_view(room);
  ASSERT_TRUE(view.interior);
  const CameraSettings camera = automatic_camera(view, 45.0f, 4.0f / 3.0f);
  EXPECT_EQ(camera.target, room.bounds().center());
  // The centre (3.5, 1.5, 1.5) sees farther along +x (4.5 to the wall) than
  // along -x (3.5): the eye looks along +x from halfway to the wall behind.
  EXPECT_FLOAT_EQ(camera.eye.x, 1.75f);
  EXPECT_FLOAT_EQ(camera.eye.y, 1.5f);
  EXPECT_FLOAT_EQ(camera.eye.z, 1.5f);
  const PointLight light = default_light(view, camera);
  EXPECT_GT(light.position.y, camera.eye.y) << "up from the eye";
  EXPECT_LT(light.position.z, camera.eye.z) << "to the left of a camera looking along +x";
  EXPECT_LT(glm::length(light.position - camera.eye), glm::length(camera.target - camera.eye));
}

TEST(AutomaticView, RoomWoundOutwardIsAClosedObjectSeenFromOutside) {
  // The same walls facing out: the centre lies inside a solid, as a mesh's does.
  Scene box = make_room(8.0f, 3.0f, 4.0f);
  for (TriangleIndices& tri : box.triangles) std::swap(tri.vertex[1], tri.vertex[2]);
  const AutomaticView view = automatic_view(box);
  EXPECT_FALSE(view.interior);
  EXPECT_EQ(automatic_camera(view, 45.0f, 1.5f), frame_bounds(box.bounds(), 45.0f, 1.5f));
}

TEST(AutomaticView, BundledScenesKeepTheOutsideCameraAndTheEmitterLight) {
  for (const char* name : {"default.obj", "tests/sphere.obj", "tests/cube.obj"}) {
    SCOPED_TRACE(name);
    const auto scene = tests::load_scene(tests::scene_path(name));
    const AutomaticView view = automatic_view(*scene);
    EXPECT_FALSE(view.interior);
    EXPECT_EQ(automatic_camera(view, 45.0f, 1.25f), frame_bounds(scene->bounds(), 45.0f, 1.25f));
  }
  const auto box = tests::load_scene(tests::scene_path("default.obj"));
  const AutomaticView view = automatic_view(*box);
  ASSERT_TRUE(view.emitter_light.has_value()) << "the default scene has a ceiling light";
  const CameraSettings any_camera{{5, 5, 5}, {0, 0, 0}, {0, 1, 0}, 30.0f};
  EXPECT_EQ(default_light(view, any_camera).position, *view.emitter_light)
      << "with emitters the light stays below them, wherever the camera is";
}

TEST(AutomaticView, KeyLightFollowsTheCameraItIsFittedTo) {
  const auto sphere = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  const AutomaticView view = automatic_view(*sphere);
  ASSERT_FALSE(view.emitter_light.has_value());
  const CameraSettings front{{0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 45.0f};
  const CameraSettings side{{4, 0, 0}, {0, 0, 0}, {0, 1, 0}, 45.0f};
  const PointLight a = default_light(view, front);
  const PointLight b = default_light(view, side);
  EXPECT_FLOAT_EQ(a.position.z, 4.0f);
  EXPECT_FLOAT_EQ(a.position.x, -kKeyLightOffset * 4.0f);
  EXPECT_FLOAT_EQ(a.position.y, kKeyLightOffset * 4.0f);
  EXPECT_FLOAT_EQ(b.position.x, 4.0f);
  EXPECT_FLOAT_EQ(b.position.z, kKeyLightOffset * 4.0f);
}

// The shared scenes may warn (dragon and sibenik name MTL files that are not there).
std::shared_ptr<const Scene> load_shared(const char* name) {
  return std::make_shared<const Scene>(
      tests::load_with_warnings(tests::shared_scene_path(name)).scene);
}

// What a user sees first: `tracelab render SCENE` with no camera and no
// light, at a small size.
void expect_lit_and_shaded(std::shared_ptr<const Scene> scene) {
  SCOPED_TRACE(scene->source);
  RenderSettings settings;
  settings.width = 160;
  settings.height = 120;
  settings.threads = 2;
  const Image image = tests::render_image(std::move(scene), settings);
  EXPECT_EQ(tests::shading_problem(image), "");
}

TEST(FirstFrame, BundledMeshWithoutEmittersIsLitAndShaded) {
  expect_lit_and_shaded(tests::load_scene(tests::scene_path("tests/sphere.obj")));
}

TEST(FirstFrame, SharedScenesAreLitAndShaded) {
  int found = 0;
  for (const char* name : {"CornellBox-Water.obj", "sponza.obj", "dragon.obj", "sibenik.obj"}) {
    if (!tests::shared_scene_exists(name)) continue;
    ++found;
    expect_lit_and_shaded(load_shared(name));
  }
  if (found == 0) GTEST_SKIP() << "no shared scenes beside the checkout";
}

TEST(FirstFrame, SponzaAndSibenikAreSeenFromInside) {
  for (const char* name : {"sponza.obj", "sibenik.obj"}) {
    if (!tests::shared_scene_exists(name)) GTEST_SKIP() << name << " is absent";
    const auto scene = load_shared(name);
    const AutomaticView view = automatic_view(*scene);
    EXPECT_TRUE(view.interior) << name;
    const Aabb box = scene->bounds();
    EXPECT_TRUE(box.contains(Aabb{view.interior_eye, view.interior_eye})) << name;
  }
  for (const char* name : {"CornellBox-Water.obj", "dragon.obj"}) {
    if (!tests::shared_scene_exists(name)) continue;
    EXPECT_FALSE(automatic_view(*load_shared(name)).interior) << name;
  }
}

}  // namespace
}  // namespace tracer
