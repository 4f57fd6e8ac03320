// The viewer's session and its speed-vs-accuracy points, without a window
// or GL: what the panel edits, how frames restart, accumulate and are measured.
#include "app/viewer/viewer_session.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "app/io/reference_images.h"
#include "app/viewer/accuracy_points.h"
#include "app/viewer/draw_rate.h"
#include "app/viewer/plot_scale.h"
#include "tests/test_scenes.h"
#include "tracer/base/error.h"
#include "tracer/image/exr_image.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

namespace tests = tracer::tests;
using tests::PrivateCache;
using tests::tiny_view;

// A setting changed in the session's struct (as the panel changes it) cancels
// the frame in flight and renders the new one; no window needed.
TEST(ViewerSession, ChangedSettingCancelsTheFrameAndRestarts) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  tracer::RenderSettings slow;
  slow.width = 400;
  slow.height = 300;
  slow.accel = "nested";
  slow.scheduler = "sequential";
  ViewerSession session(slow, true);
  session.set_scene(scene, "default.obj");
  double now = 0.0;
  session.update(0, 0, now);
  while (session.progress().pixels_done == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    session.update(0, 0, now += 0.001);
  }
  const uint64_t slow_generation = session.progress().generation;

  session.settings.accel = "octree";
  session.settings.scheduler = "queue";
  session.settings.threads = 2;
  while (!session.current_frame_complete()) {
    session.update(0, 0, now += 0.001);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_GT(session.last_complete()->generation, slow_generation);
  EXPECT_EQ(session.last_complete()->settings.accel, "octree");
  EXPECT_EQ(session.progress().frames_completed, 1u) << "the slow frame ran to its end";
  EXPECT_EQ(session.last_complete()->image, tests::render_image(scene, session.request()));
}

// What a drop on the window or the panel's file field does: a scene that
// fails to load leaves the current one in place and says why; one that loads
// replaces it and renders.
TEST(ViewerSession, OpenSceneKeepsTheCurrentOneWhenTheNewOneFails) {
  const tracer::tests::TempDir dir;
  const std::string broken = dir.write("broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  const auto first = tracer::tests::load_scene(tracer::tests::scene_path("tests/cube.obj"));
  tracer::RenderSettings settings;
  settings.width = 32;
  settings.height = 24;
  ViewerSession session(settings, true);
  session.set_scene(first, "cube.obj");

  const auto wait_for_load = [&] {
    double now = 0.0;
    while (session.loading_scene()) {
      session.update(0, 0, now += 0.01);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  };
  session.open_scene(broken);
  EXPECT_TRUE(session.loading_scene());
  wait_for_load();
  EXPECT_EQ(session.scene(), first.get());
  EXPECT_NE(session.scene_message().find("not loaded"), std::string::npos)
      << session.scene_message();
  EXPECT_NE(session.scene_message().find(broken + ":4"), std::string::npos)
      << session.scene_message();

  // What else a user may open by mistake: each is refused with its path, and
  // none blocks the load thread (a FIFO is never opened for reading).
  std::string garbage(20000, '\0');
  for (size_t i = 0; i < garbage.size(); ++i) garbage[i] = char((i * 2654435761u) >> 13);
  const std::string fifo = dir.file("pipe.obj");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path :
       {dir.write("empty.obj", ""), dir.write("garbage.obj", garbage), dir.path().string(), fifo,
        dir.file("missing.obj"), dir.write("comments.obj", "# nothing\n\n# here\n")}) {
    SCOPED_TRACE(path);
    session.open_scene(path);
    wait_for_load();
    EXPECT_EQ(session.scene(), first.get());
    EXPECT_EQ(session.scene_message().rfind("not loaded", 0), 0u) << session.scene_message();
    EXPECT_NE(session.scene_message().find(path), std::string::npos) << session.scene_message();
    if (path == dir.path().string()) {  // not "no such file": it is there, and a folder
      EXPECT_NE(session.scene_message().find("is a directory"), std::string::npos)
          << session.scene_message();
    }
  }

  const std::string sphere = tracer::tests::scene_path("tests/sphere.obj");
  session.open_scene(sphere);
  wait_for_load();
  ASSERT_NE(session.scene(), first.get());
  EXPECT_EQ(session.scene_path(), sphere);
  EXPECT_EQ(session.scene()->triangle_count(), 1280u);
  double now = 1.0;
  while (!session.current_frame_complete()) {
    session.update(0, 0, now += 0.01);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(session.last_complete()->image,
            tracer::tests::render_image(tracer::tests::load_scene(sphere), session.request()));
}

// Updates the session (no window) until done() holds; fails after 120 s.
template <typename Done>
void update_until(ViewerSession& session, double& now, Done done) {
  const auto start = std::chrono::steady_clock::now();
  while (!done()) {
    session.update(0, 0, now += 0.01);
    ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(120))
        << "still waiting; render error: " << session.render_error();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

bool passes_done(const ViewerSession& session, int passes) {
  return session.current_frame_complete() && session.passes() == passes && !session.accumulating();
}

// While nothing changes the session renders passes 1, 2, ... and shows their
// mean; after k passes that mean is the mean of the k renders with pass =
// 0 .. k - 1, pass 0 is `tracelab render`'s frame, and any change of setting
// or camera starts again from pass 0.
// The mean of passes 0 .. k - 1 of `settings`, each rendered on its own.
void expect_mean_of_passes(const ViewerSession& session, std::shared_ptr<const tracer::Scene> scene,
                           int k) {
  tracer::RenderSettings pass = session.request();
  ASSERT_EQ(pass.pass, 0);
  std::vector<glm::dvec3> sum(size_t(pass.width) * size_t(pass.height), glm::dvec3(0.0));
  for (pass.pass = 0; pass.pass < k; ++pass.pass) {
    tracer::Renderer renderer(scene);
    tracer::Image image;
    tracer::FloatImage linear;
    renderer.render(pass, image, nullptr, nullptr, &linear);
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += glm::dvec3(linear.rgb[i]);
  }
  const tracer::FloatImage mean = session.accumulated_linear();
  ASSERT_EQ(mean.rgb.size(), sum.size());
  long wrong = 0;
  for (size_t i = 0; i < sum.size(); ++i) {
    const glm::vec3 want(sum[i] * (1.0 / k));
    if (mean.rgb[i] != want) ++wrong;
    const uint8_t* shown = &session.shown_image().rgba[i * 4];
    for (int c = 0; c < 3; ++c)
      if (shown[c] != tracer::encode_channel(want[c])) ++wrong;
  }
  EXPECT_EQ(wrong, 0) << "the image on screen is not the mean of the " << k << " passes";
}

// While nothing changes the session renders passes 1, 2, ... and shows their
// mean; after k passes that mean is the mean of the k renders with pass =
// 0 .. k - 1, pass 0 is `tracelab render`'s frame, and any change of setting
// or camera starts again from pass 0.
TEST(ViewerSession, AccumulatesTheMeanOfItsPassesAndResetsOnAnyChange) {
  const PrivateCache cache;
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  ViewerSession session(tiny_view(40, 30), true);
  session.max_accumulated_spp = 4;
  session.set_scene(scene, tests::scene_path("default.obj"));
  double now = 0.0;
  update_until(session, now, [&] { return passes_done(session, 4); });
  ASSERT_EQ(session.requested_pass(), 3);
  for (int i = 0; i < 20; ++i) session.update(0, 0, now += 0.01);
  EXPECT_EQ(session.passes(), 4) << "accumulated past max_accumulated_spp";
  EXPECT_EQ(session.accumulated_spp(), 4);
  EXPECT_EQ(session.last_complete()->image, tests::render_image(scene, session.request()));
  expect_mean_of_passes(session, scene, 4);
  EXPECT_EQ(session.screenshot_image(), session.shown_image());

  // A change: the passes so far go (pass 0 of the new settings may already be in).
  session.settings.bounces = 2;
  session.update(0, 0, now += 0.01);
  EXPECT_LE(session.passes(), 1) << "a setting changed and the passes stayed";
  update_until(session, now, [&] { return passes_done(session, 4); });
  EXPECT_EQ(session.request().bounces, 2);
  expect_mean_of_passes(session, scene, 4);

  session.editable_camera().eye.x += 0.1f;
  session.camera_moved(now);
  session.update(0, 0, now += 0.01);
  EXPECT_LE(session.passes(), 1) << "the camera moved and the passes stayed";
  update_until(session, now, [&] { return passes_done(session, 4); });
  expect_mean_of_passes(session, scene, 4);

  session.accumulate = false;
  session.settings.bounces = 3;
  session.update(0, 0, now += 0.01);
  update_until(session, now, [&] { return session.current_frame_complete(); });
  for (int i = 0; i < 20; ++i) {
    session.update(0, 0, now += 0.01);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(session.passes(), 1) << "accumulate off, and a pass followed";
}

// While the camera rests the reference renders in passes to the CLI's 256
// spp; every frame shown (pass 0, and the accumulated 2 passes) becomes a
// point whose error is measured against it.
TEST(ViewerSession, ReferenceCompletesAndEveryPointGetsAnError) {
  const PrivateCache cache;
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  ViewerSession session(tiny_view(16, 12), true);
  session.max_accumulated_spp = 2;
  session.set_scene(scene, tests::scene_path("default.obj"));
  double now = 0.0;
  update_until(session, now, [&] {
    return session.reference().complete() && passes_done(session, 2) &&
           session.accuracy_points().reference_spp() == kReferenceSpp;
  });
  EXPECT_FALSE(session.reference().cached());
  EXPECT_EQ(session.reference().samples_per_pixel(), kReferenceSpp);
  const auto& points = session.accuracy_points().points();
  ASSERT_EQ(points.size(), 2u);
  for (const AccuracyPoint& p : points) {
    SCOPED_TRACE(p.configuration + ", " + std::to_string(p.passes) + " passes");
    EXPECT_EQ(p.configuration, session.configuration());
    ASSERT_TRUE(p.error.has_value());
    EXPECT_EQ(p.reference_spp, kReferenceSpp);
    EXPECT_GT(p.error->rmse, 0.0);
    EXPECT_LT(p.error->rmse, 0.5);
    EXPECT_TRUE(p.image.rgba.empty()) << "kept an image the complete reference no longer needs";
  }
  EXPECT_EQ(points[0].passes, 1);
  EXPECT_EQ(points[1].passes, 2);
  EXPECT_EQ(points[1].samples_per_pixel, 2);
  // The first point's error is the CLI's measure of pass 0 against the reference.
  const tracer::ImageError direct =
      tracer::measure_error(tracer::to_display(tests::render_image(scene, session.request())),
                            session.reference().display());
  EXPECT_EQ(points[0].error->rmse, direct.rmse);

  // Another configuration of the same view keeps the reference and adds a point.
  session.settings.bounces = 1;
  session.update(0, 0, now += 0.01);
  update_until(session, now, [&] { return session.accuracy_points().points().size() == 4u; });
  EXPECT_EQ(session.reference().samples_per_pixel(), kReferenceSpp);
  EXPECT_TRUE(session.accuracy_points().points().back().error.has_value());
  // A new view starts the reference again, and the old view's points go.
  session.editable_camera().eye.y += 0.1f;
  session.update(0, 0, now += 0.01);
  update_until(session, now, [&] {
    return session.reference().samples_per_pixel() > 0 &&
           session.accuracy_points().points().size() <= 2u && passes_done(session, 2);
  });
  EXPECT_LT(session.reference().samples_per_pixel(), kReferenceSpp);
}

// A new scene drops the chart's points and the reference (README: "a new
// scene ... starts a new reference and drops the old view's points"), even
// when its view is the same as the old scene's: only the new scene's frames
// are then measured, against the new scene's reference.
TEST(ViewerSession, NewSceneDropsThePointsAndTheReference) {
  const PrivateCache cache;
  const std::string first = tests::scene_path("default.obj");
  ViewerSession session(tiny_view(16, 12), true);
  session.max_accumulated_spp = 2;
  session.set_scene(tests::load_scene(first), first);
  double now = 0.0;
  const auto measured = [&](size_t count) {
    const auto& points = session.accuracy_points().points();
    return passes_done(session, 2) && points.size() == count &&
           std::all_of(points.begin(), points.end(),
                       [](const AccuracyPoint& p) { return p.error.has_value(); });
  };
  update_until(session, now, [&] { return measured(2); });

  const std::string second = tests::scene_path("tests/sphere.obj");
  session.open_scene(second);
  update_until(session, now, [&] { return session.scene_path() == second; });
  EXPECT_TRUE(session.accuracy_points().points().empty()) << "the old scene's points stayed";
  EXPECT_EQ(session.reference().samples_per_pixel(), 0) << "the old scene's reference stayed";
  // Wait for the complete reference: while it renders, the points are
  // re-scored against each of its passes and would race the measure below.
  update_until(session, now, [&] {
    return measured(2) && session.reference().complete() &&
           session.accuracy_points().reference_spp() == kReferenceSpp;
  });
  for (int i = 0; i < 20; ++i) session.update(0, 0, now += 0.01);
  ASSERT_EQ(session.accuracy_points().points().size(), 2u) << "points of the old scene stayed";
  const tracer::ImageError pass0 = tracer::measure_error(
      tracer::to_display(session.last_complete()->image), session.reference().display());
  EXPECT_EQ(session.accuracy_points().points()[0].error->rmse, pass0.rmse);
  EXPECT_EQ(session.accuracy_points().points()[0].render_ms,
            session.last_complete()->stats.render_ms)
      << "the old scene's time stayed";
}

// The reference progresses beside accumulation (docs/design/viewer.md,
// "Priority"): never rendering while a pass does, and pass k of the image
// waits for the reference's k-th pass, so after N passes on screen the
// reference has at least N - 1.
TEST(ViewerSession, ReferenceAlternatesWithAccumulationPasses) {
  const PrivateCache cache;
  const std::string file = tests::scene_path("default.obj");
  ViewerSession session(tiny_view(24, 18), true);
  session.max_accumulated_spp = 12;
  session.set_scene(tests::load_scene(file), file);
  double now = 0.0;
  int most_passes = 0;
  update_until(session, now, [&] {
    EXPECT_FALSE(session.accumulating() && session.reference().rendering())
        << "a pass and the reference rendered at the same time";
    EXPECT_LE(session.passes(), session.reference().passes() + 1)
        << "accumulation ran ahead of the reference";
    most_passes = std::max(most_passes, session.passes());
    return passes_done(session, 12);
  });
  EXPECT_EQ(most_passes, 12);
  EXPECT_GE(session.reference().passes(), 11);
  EXPECT_LT(session.reference().samples_per_pixel(), kReferenceSpp)
      << "the reference completed first: nothing was tested";
}

// The reference renders the frame's own light model: point lights at
// light_samples 0, area lights otherwise; a change of model is a new view
// (a new reference), a change of light samples within one is not, and the
// two models' references are cached apart.
TEST(ReferenceImages, ReferenceUsesTheFramesLightModel) {
  const std::string file = tests::scene_path("default.obj");
  const auto scene = tests::load_scene(file);
  tracer::RenderSettings point = tiny_view(8, 6), area = point, more = point;
  area.light_samples = 4;
  more.light_samples = 16;
  EXPECT_EQ(reference_settings(point, *scene).light_samples, 0);
  EXPECT_EQ(reference_settings(area, *scene).light_samples, kReferenceLightSamples);
  EXPECT_NE(view_of(point), view_of(area));
  EXPECT_EQ(view_of(area), view_of(more));
  EXPECT_NE(reference_path(file, reference_settings(point, *scene)),
            reference_path(file, reference_settings(area, *scene)));
  EXPECT_STREQ(light_model_name(light_model(point)), "point lights");
  EXPECT_STREQ(light_model_name(light_model(area)), "area lights");

  // The viewer's reference follows the model, and says which it is.
  const PrivateCache cache;
  ViewerSession session(point, true);
  session.accumulate = false;
  session.set_scene(scene, file);
  double now = 0.0;
  update_until(session, now, [&] { return session.reference().samples_per_pixel() > 0; });
  EXPECT_STREQ(session.reference().light_model(), "point lights");
  session.settings.light_samples = 4;
  update_until(session, now, [&] {
    return session.reference().view().light_samples == 1 &&
           session.reference().samples_per_pixel() > 0;
  });
  EXPECT_STREQ(session.reference().light_model(), "area lights");
}

// Every full-resolution frame's times go to the results table, per view:
// a view left and come back to keeps its rows and counts on.
TEST(ViewerSession, ResultsKeepEachViewAcrossCameraMoves) {
  const auto scene = tests::load_scene(tests::scene_path("tests/cube.obj"));
  ViewerSession session(tiny_view(16, 12), true);
  session.accumulate = false;
  session.set_scene(scene, "cube.obj");
  double now = 0.0;
  update_until(session, now, [&] { return session.current_frame_complete(); });
  const tracer::CameraSettings start = session.editable_camera();  // explicit from here on
  const auto at = [&](float eye_x) {
    return session.current_frame_complete() && session.request().camera &&
           session.request().camera->eye.x == eye_x;
  };
  update_until(session, now, [&] { return at(start.eye.x); });
  const tracer::RenderSettings first = view_of(session.request());
  session.editable_camera().eye.x += 0.5f;
  update_until(session, now, [&] { return at(start.eye.x + 0.5f); });
  const tracer::RenderSettings second = view_of(session.request());
  session.editable_camera() = start;
  update_until(session, now, [&] { return at(start.eye.x); });
  const auto back = session.results().rows_of("cube.obj", first);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0]->configuration, session.configuration());
  EXPECT_EQ(back[0]->frames, 2) << "the view came back and its row started again";
  ASSERT_EQ(session.results().rows_of("cube.obj", second).size(), 1u);
  EXPECT_EQ(session.results().rows_of("cube.obj", second)[0]->frames, 1);
  EXPECT_TRUE(session.results().rows_of("other.obj", second).empty());
  for (const ResultRow& row : session.results().rows()) {
    EXPECT_GT(row.wall().best_ms, 0.0);
    EXPECT_GT(row.cpu().best_ms, 0.0);
  }
}

// A grey 16x12 image in the CLI's reference cache for the view a 16x12
// session opens on `file` (rendered once to learn its request), as
// `tracelab render --reference` would leave it; now advances with that session.
tracer::FloatImage cache_grey_reference(const std::string& file,
                                        const std::shared_ptr<const tracer::Scene>& scene,
                                        double& now) {
  ViewerSession writer(tiny_view(16, 12), true);
  writer.accumulate = false;
  writer.set_scene(scene, file);
  update_until(writer, now, [&] { return writer.current_frame_complete(); });
  tracer::FloatImage grey(16, 12);
  for (glm::vec3& c : grey.rgb) c = glm::vec3(0.25f);
  const std::string path = reference_path(file, reference_settings(writer.request(), *scene));
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  tracer::write_exr(grey, path);
  return grey;
}

// The session's reference is the CLI's cached one and its first accuracy
// point has been measured against it.
bool measured_against_cached_reference(const ViewerSession& session) {
  return session.reference().cached() && !session.accuracy_points().points().empty() &&
         session.accuracy_points().points()[0].error.has_value();
}

// The first point's error is the last complete frame's against `reference`.
void expect_first_point_error_against(const ViewerSession& session,
                                      const tracer::FloatImage& reference) {
  const auto& points = session.accuracy_points().points();
  ASSERT_FALSE(points.empty());
  ASSERT_TRUE(points[0].error.has_value());
  const tracer::ImageError want = tracer::measure_error(
      tracer::to_display(session.last_complete()->image), tracer::to_display(reference));
  EXPECT_EQ(points[0].error->rmse, want.rmse);
}

// A reference the CLI cached for exactly this view is read, not rendered.
TEST(ViewerSession, ReadsTheReferenceTheCliCachedForThisView) {
  const PrivateCache cache;
  const std::string file = tests::scene_path("default.obj");
  const auto scene = tests::load_scene(file);
  double now = 0.0;
  const tracer::FloatImage grey = cache_grey_reference(file, scene, now);
  ViewerSession reader(tiny_view(16, 12), true);
  reader.accumulate = false;
  reader.set_scene(scene, file);
  update_until(reader, now, [&] { return measured_against_cached_reference(reader); });
  EXPECT_EQ(reader.reference().samples_per_pixel(), kReferenceSpp);
  expect_first_point_error_against(reader, grey);
}

// A view that comes back with its reference already read from the CLI's
// cache (ViewReference keeps it) measures its frames against it, and goes on
// doing so once its new frame is in. The same path (a new view that arrives
// with samples) once left ReadsTheReferenceTheCliCachedForThisView waiting
// forever under load: the cache was read before ViewReference::update()
// returned, the points' reference was cleared for the new view, and a
// cached reference never changes version again (1 run in 30 to 60 failed
// beside ctest's MPI tests; 0 in 1052 since).
TEST(ViewerSession, AViewThatComesBackMeasuresAgainstItsCachedReference) {
  const PrivateCache cache;
  const std::string file = tests::scene_path("default.obj");
  const auto scene = tests::load_scene(file);
  double now = 0.0;
  const tracer::FloatImage grey = cache_grey_reference(file, scene, now);

  ViewerSession session(tiny_view(16, 12), true);
  session.accumulate = false;
  session.set_scene(scene, file);
  const auto measured = [&] {
    return session.current_frame_complete() && measured_against_cached_reference(session);
  };
  update_until(session, now, measured);
  session.settings.width = 17;  // a transient view, then back
  update_until(session, now, [&] { return session.current_frame_complete(); });
  session.settings.width = 16;
  update_until(session, now, measured);
  // And it stays measured once the view's new frame is in and nothing changes.
  for (int i = 0; i < 300; ++i) {
    session.update(0, 0, now += 0.01);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(session.current_frame_complete());
  expect_first_point_error_against(session, grey);
}

// References are cached as EXR, read back bit for bit; a PFM an older
// tracelab cached under the same name is still read when there is no EXR.
TEST(ReferenceImages, CachedAsExrAndAnOldPfmStillRead) {
  const PrivateCache cache;
  const std::string file = tests::scene_path("tests/cube.obj");
  const auto scene = tests::load_scene(file);
  const tracer::RenderSettings view = tiny_view(8, 6);
  const Reference rendered = load_or_render_reference(file, scene, view);
  ASSERT_FALSE(rendered.cached);
  ASSERT_TRUE(rendered.path.ends_with(".exr")) << rendered.path;
  EXPECT_EQ(tracer::read_exr(rendered.path).rgb, rendered.image.rgb);
  const Reference again = load_or_render_reference(file, scene, view);
  EXPECT_TRUE(again.cached);
  EXPECT_EQ(again.image.rgb, rendered.image.rgb);

  const std::string pfm = std::filesystem::path(rendered.path).replace_extension(".pfm").string();
  tracer::FloatImage grey(8, 6);
  for (glm::vec3& c : grey.rgb) c = glm::vec3(0.25f);
  tracer::write_pfm(grey, pfm);
  EXPECT_EQ(load_or_render_reference(file, scene, view).image.rgb, rendered.image.rgb)
      << "the EXR comes first";
  std::filesystem::remove(rendered.path);
  const Reference old = load_or_render_reference(file, scene, view);
  EXPECT_TRUE(old.cached);
  EXPECT_EQ(old.path, pfm);
  EXPECT_EQ(old.image.rgb, grey.rgb);
  EXPECT_EQ(cached_reference_file(rendered.path), pfm);
}

// The cache only saves time: when its folder cannot be made (here a file
// stands where it would go) the reference is still rendered and returned,
// with a warning, and nothing is cached.
TEST(ReferenceImages, AnUnusableCacheStillGivesTheReference) {
  const PrivateCache cache;
  const std::string blocker = cache.dir().write("references", "a file, not a folder");
  const std::string file = tests::scene_path("tests/cube.obj");
  const auto scene = tests::load_scene(file);
  const Reference reference = load_or_render_reference(file, scene, tiny_view(8, 6));
  EXPECT_FALSE(reference.cached);
  EXPECT_TRUE(reference.path.empty());
  EXPECT_EQ(reference.image.width, 8);
  EXPECT_EQ(reference.image.height, 6);
  EXPECT_TRUE(std::filesystem::is_regular_file(blocker));
}

// The chart's bookkeeping: measured against the reference of its view,
// replaced when the same frame comes again (the faster time stays), other
// views off the chart, the Pareto front fastest first with falling error.
TEST(AccuracyPoints, MeasureReplaceAndParetoFront) {
  tracer::RenderSettings view = view_of(tiny_view(2, 1));
  tracer::DisplayImage reference{2, 1, std::vector<float>(6, 0.5f)};
  const auto point = [&](const std::string& name, double ms, uint8_t grey) {
    AccuracyPoint p;
    p.configuration = name;
    p.view = view;
    p.render_ms = ms;
    p.image = tracer::Image(2, 1);
    for (size_t i = 0; i < p.image.rgba.size(); ++i) p.image.rgba[i] = i % 4 == 3 ? 255 : grey;
    return p;
  };
  AccuracyPoints points;
  points.add(point("slow exact", 100.0, 128));  // 128/255: 0.00196 from 0.5
  points.add(point("fast rough", 1.0, 200));
  points.add(point("slower rough", 50.0, 220));
  EXPECT_FALSE(points.points()[0].error.has_value()) << "measured with no reference";
  points.set_reference(view, reference, 8, false);
  for (const AccuracyPoint& p : points.points()) {
    ASSERT_TRUE(p.error.has_value()) << p.configuration;
    EXPECT_EQ(p.reference_spp, 8);
    EXPECT_FALSE(p.image.rgba.empty()) << "the reference may still improve";
  }
  EXPECT_EQ(points.pareto_front(), (std::vector<size_t>{1, 0}));
  points.add(point("fast rough", 3.0, 200));
  ASSERT_EQ(points.points().size(), 3u);
  EXPECT_EQ(points.points()[1].render_ms, 1.0);
  points.set_reference(view, reference, 256, true);
  EXPECT_TRUE(points.points()[0].image.rgba.empty()) << "kept after the reference completed";
  tracer::RenderSettings other = view;
  other.width = 3;
  points.set_reference(view_of(other), {}, 0, false);
  EXPECT_TRUE(points.points().empty()) << "points of another view stayed on the chart";
}

// The panel's render, rays and Mrays/s rows are one set of passes: the sum
// over the accumulated passes of what each pass rendered alone, so rays over
// render time is the Mrays/s shown. A tree kept from an earlier frame says
// so, with the time it took to build, instead of a 0 ms build.
TEST(ViewerSession, StatsSumTheAccumulatedPassesAndACachedTreeSaysSo) {
  const PrivateCache cache;
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  tracer::RenderSettings settings = tiny_view(40, 30);
  settings.accel = "octree";
  ViewerSession session(settings, true);
  session.max_accumulated_spp = 3;
  session.set_scene(scene, tests::scene_path("default.obj"));
  double now = 0.0;
  update_until(session, now, [&] { return passes_done(session, 3); });
  const tracer::FrameStats& f = session.accumulated_stats();
  EXPECT_EQ(session.accumulated_stats_passes(), 3);
  uint64_t rays = 0, primary = 0, boxes = 0;
  tracer::RenderSettings pass = session.request();
  for (pass.pass = 0; pass.pass < 3; ++pass.pass) {
    tracer::Renderer renderer(scene);
    tracer::Image image;
    const tracer::FrameStats alone = renderer.render(pass, image);
    rays += alone.rays.total();
    primary += alone.rays.primary;
    boxes += alone.traversal.boxes_tested;
  }
  EXPECT_EQ(f.rays.total(), rays);
  EXPECT_EQ(f.rays.primary, primary);
  EXPECT_EQ(f.traversal.boxes_tested, boxes);
  const auto& history = session.history();
  ASSERT_GE(history.size(), 3u);
  double render_ms = 0.0;
  for (size_t i = history.size() - 3; i < history.size(); ++i) render_ms += history[i].render_ms;
  EXPECT_DOUBLE_EQ(f.render_ms, render_ms);
  EXPECT_DOUBLE_EQ(f.mrays_per_second(), double(f.rays.total()) / (f.render_ms * 1e3));
  EXPECT_FALSE(f.tree_cached) << "the session's first frame built its tree";
  const double built_ms = f.build_ms;
  EXPECT_GT(built_ms, 0.0);

  // Samples per pixel change the frame, not the tree: pass 0 reuses it.
  session.settings.spp = 2;
  session.max_accumulated_spp = 2;
  update_until(session, now, [&] { return passes_done(session, 1); });
  EXPECT_TRUE(session.accumulated_stats().tree_cached);
  EXPECT_EQ(session.accumulated_stats().build_ms, 0.0);
  EXPECT_EQ(session.accumulated_stats().tree_build_ms, built_ms);
}

// Resizing the window and back, or moving the camera and putting it back,
// finds that view's reference passes and chart points again; sizes passed
// through on the way do not push them out.
TEST(ViewerSession, ComingBackToAViewFindsItsReferenceAndPoints) {
  const PrivateCache cache;
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  ViewerSession session(tiny_view(16, 12), true);
  session.max_accumulated_spp = 1;
  session.set_scene(scene, tests::scene_path("default.obj"));
  double now = 0.0;
  update_until(session, now, [&] {
    return session.reference().complete() && passes_done(session, 1) &&
           session.accuracy_points().reference_spp() == kReferenceSpp;
  });
  const int reference_spp = session.reference().samples_per_pixel();
  const tracer::RenderSettings first_view = session.reference().view();
  // Transient sizes (a resize drag), each rendered until its frame is in.
  for (int width = 17; width < 17 + 2 * int(ViewReference::kKeptViews); ++width) {
    session.settings.width = width;
    update_until(session, now, [&] { return passes_done(session, 1); });
  }
  session.settings.width = 16;
  session.update(0, 0, now += 0.01);
  EXPECT_EQ(session.reference().view(), first_view);
  EXPECT_GE(session.reference().samples_per_pixel(), reference_spp)
      << "the reference of the view it came back to started again";
  update_until(session, now, [&] { return passes_done(session, 1); });
  const auto& points = session.accuracy_points().points();
  ASSERT_FALSE(points.empty());
  for (const AccuracyPoint& p : points) EXPECT_EQ(p.view, first_view);
  EXPECT_TRUE(points[0].error.has_value());
}

// A screenshot's image and window files carry one stamp.
TEST(ViewerSession, ScreenshotPairSharesOneStamp) {
  ViewerSession session(tiny_view(8, 6), true);
  session.set_scene(tests::load_scene(tests::scene_path("tests/cube.obj")), "dir/cube.obj");
  const std::string stamp = ViewerSession::screenshot_stamp();
  const std::string image = session.screenshot_name("", stamp);
  const std::string window = session.screenshot_name("-window", stamp);
  EXPECT_EQ(image.substr(0, image.size() - 4) + "-window.png", window);
  EXPECT_NE(image.find("cube"), std::string::npos);
  EXPECT_NE(image.find(stamp), std::string::npos);
}

// The panel's "UI n draws/s" counts back from when it is read: after a
// second without a draw it is 0, not the last burst's rate.
TEST(DrawRate, DecaysToZeroWhenIdle) {
  DrawRate rate;
  for (int i = 0; i < 26; ++i) rate.drew(10.0 + i * 0.03);
  EXPECT_EQ(rate.in_last_second(10.8), 26);
  EXPECT_EQ(rate.in_last_second(11.4), 12);  // 10.42 .. 10.75
  EXPECT_EQ(rate.in_last_second(60.0), 0);
  rate.drew(60.0);
  EXPECT_EQ(rate.in_last_second(60.0), 1);
}

// One slow frame among many fast ones is clipped (and counted) instead of
// flattening the others; a steady series keeps its slowest at the top.
TEST(PlotScale, ClipsAnOutlierAndKeepsASteadySeries) {
  std::vector<float> times(300, 40.0f);
  for (size_t i = 0; i < times.size(); ++i) times[i] += float(i % 7);
  const PlotScale steady = robust_plot_scale(times);
  EXPECT_FALSE(steady.robust);
  EXPECT_EQ(steady.clipped, 0);
  EXPECT_GE(steady.top, 46.0f);
  times[120] = 249000.0f;
  const PlotScale robust = robust_plot_scale(times);
  EXPECT_TRUE(robust.robust);
  EXPECT_EQ(robust.clipped, 1);
  EXPECT_EQ(robust.slowest, 249000.0f);
  EXPECT_LT(robust.top, 100.0f);
  EXPECT_GE(robust.top, 46.0f);
  EXPECT_EQ(robust_plot_scale({}).clipped, 0);
  const std::vector<float> two = {600.0f, 1300.0f};  // too few for a percentile
  EXPECT_FALSE(robust_plot_scale(two).robust);
  EXPECT_EQ(robust_plot_scale(two).clipped, 0);
}

// Views kept aside: a view left comes back with its points; of the views
// kept, the one measured against the poorest reference goes first.
TEST(AccuracyPoints, KeepsOtherViewsPointsForWhenTheyComeBack) {
  const tracer::DisplayImage reference{2, 1, std::vector<float>(6, 0.5f)};
  const auto view = [](int width) { return view_of(tiny_view(width, 1)); };
  const auto point = [&](int width) {
    AccuracyPoint p;
    p.configuration = "c";
    p.view = view(width);
    p.image = tracer::Image(width, 1);
    return p;
  };
  AccuracyPoints points;
  points.add(point(2));
  points.set_reference(view(2), reference, 8, false);
  ASSERT_TRUE(points.points()[0].error.has_value());
  for (int width = 3; width < 3 + 2 * int(AccuracyPoints::kKeptViews); ++width) {
    points.set_reference(view(width), {}, 0, false);
    points.add(point(width));
    for (const AccuracyPoint& p : points.points()) EXPECT_EQ(p.view, view(width));
  }
  points.set_reference(view(2), {}, 0, false);
  ASSERT_EQ(points.points().size(), 1u) << "the measured view was pushed out by unmeasured ones";
  EXPECT_EQ(points.points()[0].view, view(2));
  EXPECT_TRUE(points.points()[0].error.has_value());
  EXPECT_LE(points.kept_points().size(), AccuracyPoints::kKeptViews);
}

}  // namespace
}  // namespace tracelab
