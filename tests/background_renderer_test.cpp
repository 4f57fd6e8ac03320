// The viewer's render thread (background_renderer.h): it renders what
// Renderer renders, bit for bit; a changed setting cancels the frame in flight
// and starts again; finished rows can be taken before the frame ends; bad
// settings come back as an error, not a crash. In tracelab_thread_tests, which
// CI runs under ThreadSanitizer.
#include "tracer/render/background_renderer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>

#include "tests/test_scenes.h"
#include "tracer/render/renderer.h"

namespace tracer {
namespace {

RenderSettings small_frame() {
  RenderSettings s;
  s.width = 40;
  s.height = 30;
  s.threads = 2;
  return s;
}

// A frame that takes seconds (every ray tests every triangle, one thread), so
// a test can act while it is in flight.
RenderSettings slow_frame() {
  RenderSettings s;
  s.width = 400;
  s.height = 300;
  s.accel = "nested";
  s.scheduler = "sequential";
  return s;
}

void wait_until_some_pixels_done(const BackgroundRenderer& renderer) {
  while (renderer.progress().pixels_done == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

TEST(BackgroundRenderer, RendersWhatRendererRenders) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  BackgroundRenderer background;
  background.set_scene(scene);
  background.request(small_frame());
  background.wait_idle();
  const auto frame = background.take_finished_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->error, "");
  EXPECT_TRUE(frame->stats.complete);
  EXPECT_EQ(frame->settings, small_frame());
  EXPECT_EQ(frame->image, tests::render_image(scene, small_frame()));
  EXPECT_EQ(frame->costs.width, 40);
  EXPECT_GT(frame->costs.triangles[frame->costs.index(20, 15)], 0u);

  // The same request again is not a new frame.
  background.request(small_frame());
  background.wait_idle();
  EXPECT_FALSE(background.take_finished_frame().has_value());
  EXPECT_EQ(background.progress().frames_completed, 1u);
}

// The linear colour comes along, for the viewer's accumulation and reference.
TEST(BackgroundRenderer, FinishedFrameCarriesTheLinearImage) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  BackgroundRenderer background;
  background.set_scene(scene);
  RenderSettings pass = small_frame();
  pass.pass = 2;
  background.request(pass);
  background.wait_idle();
  const auto frame = background.take_finished_frame();
  ASSERT_TRUE(frame.has_value());
  Renderer renderer(scene);
  Image image;
  FloatImage linear;
  renderer.render(pass, image, nullptr, nullptr, &linear);
  EXPECT_EQ(frame->image, image);
  ASSERT_EQ(frame->linear.width, linear.width);
  EXPECT_EQ(frame->linear.rgb, linear.rgb);
}

// stop() cancels the frame in flight; nothing renders until the next
// request, which renders even when its settings are the stopped ones.
TEST(BackgroundRenderer, StopCancelsAndTheSameRequestRendersAgain) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  BackgroundRenderer background;
  background.set_scene(scene);
  const uint64_t stopped = background.request(slow_frame());
  wait_until_some_pixels_done(background);
  background.stop();
  background.wait_idle();
  EXPECT_FALSE(background.take_finished_frame().has_value()) << "the stopped frame completed";
  EXPECT_FALSE(background.progress().busy);

  RenderSettings small = small_frame();
  background.request(small);
  background.stop();
  const uint64_t again = background.request(small);
  EXPECT_GT(again, stopped);
  background.wait_idle();
  auto frame = background.take_finished_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->generation, again);
  EXPECT_EQ(frame->image, tests::render_image(scene, small));
}

TEST(BackgroundRenderer, ChangedSettingCancelsTheFrameInFlightAndRestarts) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  BackgroundRenderer background;
  background.set_scene(scene);
  background.request(slow_frame());
  wait_until_some_pixels_done(background);
  const uint64_t first = background.progress().generation;

  RenderSettings changed = small_frame();
  changed.ambient = 0.3f;
  background.request(changed);
  background.wait_idle();
  const auto frame = background.take_finished_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_GT(frame->generation, first);
  EXPECT_EQ(frame->settings, changed);
  EXPECT_EQ(frame->image, tests::render_image(scene, changed));
  // The slow frame never completed: it was cancelled, not finished first.
  EXPECT_EQ(background.progress().frames_completed, 1u);
}

TEST(BackgroundRenderer, FinishedRowsArriveBeforeTheFrameEndsAndMatchIt) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  RenderSettings settings = slow_frame();
  settings.width = 64;
  settings.height = 48;
  BackgroundRenderer background;
  background.set_scene(scene);
  background.request(settings);

  Image shown;
  TraversalImage costs;
  std::vector<bool> row_seen(size_t(settings.height), false);
  bool rows_while_busy = false;
  for (;;) {
    const bool busy_before = background.progress().busy;
    if (const auto span = background.take_finished_rows(shown, costs)) {
      rows_while_busy |= busy_before && background.progress().busy;
      for (int y = span->y0; y < span->y1; ++y) row_seen[size_t(y)] = true;
    }
    if (const auto frame = background.take_finished_frame()) {
      while (const auto span = background.take_finished_rows(shown, costs))
        for (int y = span->y0; y < span->y1; ++y) row_seen[size_t(y)] = true;
      EXPECT_EQ(shown, frame->image);
      EXPECT_EQ(costs.boxes, frame->costs.boxes);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(rows_while_busy);
  for (int y = 0; y < settings.height; ++y) EXPECT_TRUE(row_seen[size_t(y)]) << "row " << y;
}

TEST(BackgroundRenderer, BadSettingsComeBackAsAnErrorAndTheNextRequestRenders) {
  const auto scene = tests::load_scene(tests::scene_path("tests/cube.obj"));
  BackgroundRenderer background;
  background.set_scene(scene);
  RenderSettings bad = small_frame();
  bad.width = 0;
  background.request(bad);
  background.wait_idle();
  auto frame = background.take_finished_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_NE(frame->error.find("--width"), std::string::npos) << frame->error;
  EXPECT_TRUE(frame->image.rgba.empty());

  background.request(small_frame());
  background.wait_idle();
  frame = background.take_finished_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->error, "");
  EXPECT_EQ(frame->image, tests::render_image(scene, small_frame()));
}

TEST(BackgroundRenderer, NewSceneRestartsAndRestartRendersAgain) {
  const auto cube = tests::load_scene(tests::scene_path("tests/cube.obj"));
  const auto sphere = tests::load_scene(tests::scene_path("tests/sphere.obj"));
  BackgroundRenderer background;
  background.request(small_frame());  // no scene yet: nothing renders
  background.wait_idle();
  EXPECT_FALSE(background.take_finished_frame().has_value());

  background.set_scene(cube);
  background.wait_idle();
  ASSERT_TRUE(background.take_finished_frame().has_value());
  background.set_scene(sphere);
  background.wait_idle();
  auto frame = background.take_finished_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->image, tests::render_image(sphere, small_frame()));

  background.restart();
  background.wait_idle();
  frame = background.take_finished_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(background.progress().frames_completed, 3u);
}

TEST(BackgroundRenderer, DestroyedMidFrameStopsWithoutWaitingForTheFrame) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  auto background = std::make_unique<BackgroundRenderer>();
  background->set_scene(scene);
  background->request(slow_frame());
  wait_until_some_pixels_done(*background);
  background.reset();  // would take seconds if cancel did not reach the frame
  SUCCEED();
}

}  // namespace
}  // namespace tracer
