// The viewer's lights, named views and fly speed, without a window: what the
// panel's Lights and Views sections call, and the view file they write.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/io/view_file.h"
#include "app/viewer/orbit_camera.h"
#include "app/viewer/view_bookmarks.h"
#include "app/viewer/viewer_session.h"
#include "tests/test_scenes.h"
#include "tracer/base/error.h"
#include "tracer/base/read_file.h"
#include "tracer/scene/automatic_view.h"

namespace tracelab {
namespace {

namespace tests = tracer::tests;

// Updates until the frame on screen is complete; fails after 60 s.
void finish_frame(ViewerSession& session, double& now) {
  const auto start = std::chrono::steady_clock::now();
  do {
    session.update(0, 0, now += 0.01);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
  } while (!session.current_frame_complete());
}

TEST(ViewerLights, FirstFrameIsLitAsRenderLightsIt) {
  const auto sphere = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  ViewerSession session(tests::tiny_view(48, 36), true);
  session.set_scene(sphere, "sphere.obj");
  double now = 0.0;
  finish_frame(session, now);
  EXPECT_EQ(session.light_origin(), ViewerSession::LightOrigin::fitted);
  ASSERT_EQ(session.lights().size(), 1u);
  const tracer::Renderer renderer(sphere);
  EXPECT_EQ(session.lights()[0], renderer.shading_for(session.request()).lights.at(0));
  EXPECT_TRUE(session.request().lights.empty())
      << "the fitted light is sent as none: the key of the reference `render` caches";
  EXPECT_EQ(session.last_complete()->image, tests::render_image(sphere, tests::tiny_view(48, 36)));
}

TEST(ViewerLights, EditingALightRestartsTheFrameAndBadEditsAreRefused) {
  const auto sphere = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  ViewerSession session(tests::tiny_view(32, 24), true);
  session.set_scene(sphere, "sphere.obj");
  double now = 0.0;
  finish_frame(session, now);
  const uint64_t first = session.last_complete()->generation;

  tracer::PointLight moved = session.lights()[0];
  moved.position.x += 1.0f;
  moved.intensity = 2.0f;
  ASSERT_TRUE(session.set_light(0, moved));
  EXPECT_EQ(session.light_origin(), ViewerSession::LightOrigin::edited);
  finish_frame(session, now);
  EXPECT_GT(session.last_complete()->generation, first);
  ASSERT_EQ(session.request().lights.size(), 1u);
  EXPECT_EQ(session.request().lights[0], moved);
  EXPECT_EQ(session.last_complete()->image, tests::render_image(sphere, session.request()));
  EXPECT_EQ(view_of(session.request()).lights, session.request().lights)
      << "lights are part of the view the reference is for";

  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const tracer::PointLight& bad :
       {tracer::PointLight{{nan, 0, 0}, 1}, tracer::PointLight{{0, 5e12f, 0}, 1},
        tracer::PointLight{{0, 0, 0}, -1}, tracer::PointLight{{0, 0, 0}, 2e6f},
        tracer::PointLight{{0, 0, 0}, nan}}) {
    EXPECT_FALSE(session.set_light(0, bad));
    EXPECT_EQ(session.lights()[0], moved);
  }
  EXPECT_FALSE(session.set_light(7, moved)) << "no light 8";
  EXPECT_FALSE(session.set_headlight(true, nan));
  EXPECT_FALSE(session.headlight());

  session.add_light();
  EXPECT_EQ(session.lights().size(), 2u);
  session.remove_light(0);
  session.remove_light(0);
  EXPECT_TRUE(session.lights().empty());
  session.update(0, 0, now += 0.01);
  ASSERT_EQ(session.request().lights.size(), 1u) << "no light: one of no intensity";
  EXPECT_EQ(session.request().lights[0].intensity, 0.0f);
}

TEST(ViewerLights, HeadlightFollowsTheCamera) {
  const auto sphere = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  ViewerSession session(tests::tiny_view(32, 24), true);
  session.set_scene(sphere, "sphere.obj");
  double now = 0.0;
  ASSERT_TRUE(session.set_headlight(true, 0.5f));
  session.update(0, 0, now += 0.01);
  ASSERT_EQ(session.request().lights.size(), 2u) << "the fitted light, then the headlight";
  EXPECT_EQ(session.request().lights[1].position, session.shown_camera().eye);
  EXPECT_EQ(session.request().lights[1].intensity, 0.5f);
  const tracer::PointLight fitted = session.request().lights[0];

  orbit(session.editable_camera(), 0.7f, 0.2f);
  session.camera_moved(now);
  session.update(0, 0, now += 0.01);
  ASSERT_EQ(session.request().lights.size(), 2u);
  EXPECT_EQ(session.request().lights[1].position, session.camera->eye);
  EXPECT_EQ(session.request().lights[0], fitted) << "the scene's light stays where it is";
  finish_frame(session, now);
  EXPECT_EQ(session.last_complete()->image, tests::render_image(sphere, session.request()));
}

TEST(ViewerLights, NewSceneDropsTheLightsOfTheOldOne) {
  tracer::RenderSettings settings = tests::tiny_view(32, 24);
  settings.lights = {{{0.0f, 3.0f, 0.0f}, 0.8f}};  // --light, for the first scene
  ViewerSession session(settings, true);
  const auto cube = tests::load_scene(tests::scene_path("tests/cube.obj"));
  session.set_scene(cube, "cube.obj");
  double now = 0.0;
  session.update(0, 0, now += 0.01);
  EXPECT_EQ(session.light_origin(), ViewerSession::LightOrigin::command_line);
  EXPECT_EQ(session.request().lights, settings.lights);

  const std::string sphere_path = tests::scene_path("tests/sphere.obj");
  session.open_scene(sphere_path);
  while (session.loading_scene()) {
    session.update(0, 0, now += 0.01);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  session.update(0, 0, now += 0.01);
  ASSERT_EQ(session.scene_path(), sphere_path);
  EXPECT_EQ(session.light_origin(), ViewerSession::LightOrigin::fitted);
  const tracer::AutomaticView view = tracer::automatic_view(*session.scene());
  ASSERT_EQ(session.lights().size(), 1u);
  EXPECT_EQ(session.lights()[0], tracer::default_light(view, session.shown_camera()));
  EXPECT_TRUE(session.request().lights.empty()) << "the new scene's default light";

  session.add_light();  // edited lights are the old scene's too
  session.set_scene(cube, "cube.obj");
  session.update(0, 0, now += 0.01);
  EXPECT_EQ(session.light_origin(), ViewerSession::LightOrigin::fitted);
  EXPECT_EQ(session.lights().size(), 1u);
}

TEST(FlySpeed, FollowsTheViewsDistanceWithinTheScenesSize) {
  tracer::CameraSettings near{{0, 0, 1}, {0, 0, 0}, {0, 1, 0}, 45.0f};
  tracer::CameraSettings far{{0, 0, 100}, {0, 0, 0}, {0, 1, 0}, 45.0f};
  EXPECT_FLOAT_EQ(fly_speed(near, 40.0f, false), 0.5f);
  EXPECT_FLOAT_EQ(fly_speed(near, 40.0f, true), 2.0f) << "Shift: four times";
  EXPECT_FLOAT_EQ(fly_speed(far, 40.0f, false), 10.0f) << "a quarter of the scene at most";
  tracer::CameraSettings touching{{0, 0, 1e-6f}, {0, 0, 0}, {0, 1, 0}, 45.0f};
  EXPECT_FLOAT_EQ(fly_speed(touching, 40.0f, false), 0.04f) << "a thousandth at least";
  EXPECT_GT(fly_speed(near, std::numeric_limits<float>::quiet_NaN(), false), 0.0f);
}

// --- The view file -----------------------------------------------------------

std::vector<NamedView> two_views() {
  return {{"front", {{0.1f, 0.2f, 3.0f}, {0, 0.8f, 0}, {0, 1, 0}, 45.0f}},
          {"from the side, wide", {{-4.25f, 1e-7f, 1.0f / 3.0f}, {1, 2, 3}, {0, 0, 1}, 90.5f}}};
}

TEST(ViewFile, RoundTripIsExact) {
  const std::vector<NamedView> views = two_views();
  const std::string text = format_views(views);
  EXPECT_EQ(parse_views(text, "v.txt"), views) << text;
  EXPECT_EQ(format_views(parse_views(text, "v.txt")), text);
  EXPECT_EQ(text.rfind("# tracelab views", 0), 0u) << text;

  const tests::TempDir dir;
  const std::string path = dir.file("views.txt");
  write_view_file(path, views);
  EXPECT_EQ(read_view_file(path), views);
  EXPECT_TRUE(parse_views("\n# only a comment\n   \n", "v.txt").empty());
  EXPECT_EQ(parse_views("eye=0,0,1 target=0,0,0 up=0,1,0 fov=45 name=a b\r\n", "v.txt")[0].name,
            "a b")
      << "CRLF and a name with spaces";
}

TEST(ViewFile, BuiltInReportViewIsTheAutomaticCameraOfCornellBoxWater) {
  ASSERT_FALSE(builtin_views().empty());
  EXPECT_EQ(builtin_views()[0].name, "report: CornellBox-Water");
  if (!tests::shared_scene_exists("CornellBox-Water.obj"))
    GTEST_SKIP() << "CornellBox-Water.obj is absent";
  const auto water = tests::load_scene(tests::shared_scene_path("CornellBox-Water.obj"));
  EXPECT_EQ(builtin_views()[0].camera,
            tracer::frame_bounds(water->bounds(), 45.0f, 1024.0f / 768.0f));
}

TEST(ViewFile, EachFaultNamesTheFileAndLine) {
  const std::string good = "eye=0,0,1 target=0,0,0 up=0,1,0 fov=45 name=ok\n";
  const struct {
    std::string text;
    std::string says;
  } cases[] = {
      {good + "eye=0,0,1 target=0,0,0 up=0,1,0 fov=45\n", "v.txt:2: expected name="},
      {good + "eye=0,0 target=0,0,0 up=0,1,0 fov=45 name=x\n", "v.txt:2: eye: '0,0'"},
      {"eye=nan,0,1 target=0,0,0 up=0,1,0 fov=45 name=x\n", "v.txt:1: eye: 'nan' is not a finite"},
      {"eye=1e39,0,1 target=0,0,0 up=0,1,0 fov=45 name=x\n",
       "v.txt:1: eye: '1e39' is not a finite"},
      {"eye=1e20,0,1 target=0,0,0 up=0,1,0 fov=45 name=x\n", "v.txt:1: eye: 1e20 lies beyond"},
      {"eye=0,0,1 target=0,0,0 up=0,1,0 fov=200 name=x\n", "v.txt:1: camera: field of view"},
      {"eye=0,0,0 target=0,0,0 up=0,1,0 fov=45 name=x\n", "v.txt:1: camera: eye and target"},
      {"eye=0,0,1 target=0,0,0 up=0,1,0 fov=4x5 name=x\n", "v.txt:1: fov: '4x5' is not a number"},
      {"eye=0,0,1 target=0,0,0 up=0,1,0 fov=45 name=\n", "v.txt:1: a view needs a name"},
      {good + good, "v.txt:2: a second view named 'ok'"},
      {"eye=0,0,1 target=0,0,0 up=0,1,0 fov=45 name=report: CornellBox-Water\n",
       "v.txt:1: 'report: CornellBox-Water' is a built-in"},
      {good + std::string("\x89PNG\r\n\x1a\n\0\0", 10), "v.txt:2: not a text line (byte 0x89"},
      {"view 0 0 1\n", "v.txt:1: expected eye="},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      parse_views(c.text, "v.txt");
      ADD_FAILURE() << "accepted";
    } catch (const tracer::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    }
  }
}

TEST(ViewBookmarks, SaveReplaceDeleteAndUnreadableFiles) {
  const tests::TempDir dir;
  const std::string path = dir.file("views.txt");
  ViewBookmarks bookmarks;
  bookmarks.open(path);  // missing: a new file
  EXPECT_FALSE(bookmarks.failed()) << bookmarks.message();
  EXPECT_EQ(bookmarks.all().size(), builtin_views().size());
  const tracer::CameraSettings a{{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 45.0f};
  const tracer::CameraSettings b{{3, 0, 0}, {0, 0, 0}, {0, 1, 0}, 30.0f};
  ASSERT_TRUE(bookmarks.save("a", a)) << bookmarks.message();
  ASSERT_TRUE(bookmarks.save("b", b));
  ASSERT_TRUE(bookmarks.save("a", b)) << "replaces";
  EXPECT_EQ(read_view_file(path), (std::vector<NamedView>{{"a", b}, {"b", b}}));
  EXPECT_FALSE(bookmarks.save("report: CornellBox-Water", a)) << "a built-in's name";
  EXPECT_FALSE(bookmarks.save("", a));
  EXPECT_FALSE(bookmarks.save("eye on target", {{0, 0, 0}, {0, 0, 0}, {0, 1, 0}, 45.0f}));
  ASSERT_TRUE(bookmarks.remove("a"));
  EXPECT_FALSE(bookmarks.remove("a"));
  EXPECT_FALSE(bookmarks.remove("report: CornellBox-Water")) << "built-ins stay";
  ViewBookmarks again;
  again.open(path);
  EXPECT_EQ(again.all().back().name, "b");

  // Unreadable: a message, and saving does not overwrite what could not be read.
  const std::string broken = dir.write("broken.txt", "eye=1,2\n");
  for (const std::string& bad : {broken, dir.path().string()}) {
    ViewBookmarks bookmarks_of_bad;
    bookmarks_of_bad.open(bad);
    EXPECT_TRUE(bookmarks_of_bad.failed());
    EXPECT_NE(bookmarks_of_bad.message().find(bad), std::string::npos)
        << bookmarks_of_bad.message();
    EXPECT_FALSE(bookmarks_of_bad.save("c", a));
  }
  EXPECT_EQ(tracer::read_regular_file(broken, "test", 1000), "eye=1,2\n");
  ViewBookmarks no_file;
  EXPECT_FALSE(no_file.save("c", a));
  EXPECT_NE(no_file.message().find("--view-file"), std::string::npos);
}

}  // namespace
}  // namespace tracelab
