// The viewer's display path, headless on OSMesa (ctest: osmesa.*): a tracer
// frame goes through the session, the texture upload, the shaders/ pass and
// the ImGui panel into a real GL 3.3 core framebuffer, which is read back.
// The image area must hold the tracer's bytes after the display transform,
// the panel must hold text, and both must survive a resize. Also here,
// because they need the viewer's code but no window: the panel offers what
// the CLI accepts, and a changed setting restarts the frame.
#include <GL/osmesa.h>
#include <backends/imgui_impl_opengl3.h>
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include "app/cli_options.h"
#include "app/display/gl_api.h"  // first: the GL prototypes, before osmesa.h includes gl.h
#include "app/display/viewer_display.h"
#include "app/display/viewer_panel.h"
#include "app/reference_images.h"
#include "app/viewer_session.h"
#include "tests/test_scenes.h"
#include "tracer/error.h"
#include "tracer/renderer.h"
#include "tracer/stage_table.h"

namespace tracelab {
namespace {

namespace tests = tracer::tests;

// An OSMesa GL 3.3 core context over a buffer we own, with ImGui on it.
class HeadlessDisplay {
 public:
  HeadlessDisplay(int width, int height) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) return;
    resize(width, height);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    display::style_viewer_panel();
    backend_ = ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~HeadlessDisplay() {
    if (backend_) ImGui_ImplOpenGL3_Shutdown();
    if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
    if (context_) OSMesaDestroyContext(context_);
  }
  bool ready() const { return context_ && made_current_ && backend_; }

  void resize(int width, int height) {
    width_ = width;
    height_ = height;
    buffer_.assign(size_t(width) * size_t(height) * 4, 0);
    made_current_ = OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height);
  }

  // One UI frame, as the GLFW loop does it minus the window.
  display::PanelActions frame(ViewerSession& session, display::ViewerDisplay& display, double now) {
    const display::WindowLayout layout =
        display::layout_window(width_, height_, std::min(display::kPanelWidth, width_ / 2));
    const ViewerSession::Update update =
        session.update(layout.image_area.width, layout.image_area.height, now);
    session.record_upload_ms(display.upload(session, update));
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width_), float(height_));
    io.DeltaTime = 1.0f / 60.0f;
    const display::PanelActions actions = display.draw(session, width_, height_, {});
    glFinish();
    return actions;
  }

  // Frames until the session's current frame is complete, then two more so
  // ImGui has laid the panel out with the final numbers.
  void frames_until_complete(ViewerSession& session, display::ViewerDisplay& display) {
    const auto start = std::chrono::steady_clock::now();
    double now = 0.0;
    frame(session, display, now += 0.016);  // sends the request for the current size
    while (!session.current_frame_complete()) {
      frame(session, display, now += 0.016);
      ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(120))
          << "the frame never completed: " << session.render_error();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    frame(session, display, now += 0.016);
    frame(session, display, now += 0.016);
  }

  // The window pixel (x, y), y = 0 the top row; OSMesa's row 0 is the bottom.
  const uint8_t* pixel(int x, int y) const {
    return &buffer_[(size_t(height_ - 1 - y) * size_t(width_) + size_t(x)) * 4];
  }
  int width() const { return width_; }
  int height() const { return height_; }
  // The window as a PNG, for a person to look at (TRACELAB_OSMESA_DUMP=dir).
  void dump(const std::string& name) const {
    const char* dir = std::getenv("TRACELAB_OSMESA_DUMP");
    if (!dir) return;
    tracer::Image image(width_, height_);
    for (int y = 0; y < height_; ++y)
      std::copy_n(pixel(0, y), size_t(width_) * 4, image.pixel(0, y));
    tracer::write_png(image, std::string(dir) + "/" + name + ".png");
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<uint8_t> buffer_;
  int width_ = 0, height_ = 0;
  bool made_current_ = false;
  bool backend_ = false;
};

tracer::RenderSettings viewer_settings() {
  tracer::RenderSettings s;
  s.threads = 2;
  return s;
}

// Every pixel of the image rectangle against the traced frame, after the
// display transform (exact in identity, within 1 otherwise: GPU pow).
void expect_image_area_shows(const HeadlessDisplay& window, const display::ScreenRect& rect,
                             const tracer::Image& traced,
                             const display::DisplaySettings& settings) {
  ASSERT_EQ(rect.width, traced.width);
  ASSERT_EQ(rect.height, traced.height);
  const int tolerance = settings.identity() ? 0 : 1;
  long wrong = 0;
  for (int y = 0; y < traced.height; ++y)
    for (int x = 0; x < traced.width; ++x) {
      const uint8_t* shown = window.pixel(rect.x + x, rect.y + y);
      const uint8_t* want = traced.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(shown[c]) - int(display::display_colour(want[c], settings))) > tolerance) {
          if (wrong++ < 5)
            ADD_FAILURE() << "pixel (" << x << ", " << y << ") channel " << c << ": shown "
                          << int(shown[c]) << ", traced " << int(want[c]) << ", expected "
                          << int(display::display_colour(want[c], settings));
          break;
        }
    }
  EXPECT_EQ(wrong, 0) << "of " << traced.width * traced.height << " pixels";
}

// Text in ImGui's dark style is near-white on a dark window: count the rows of
// the panel that hold such pixels, i.e. lines of text.
int text_rows_in(const HeadlessDisplay& window, const display::ScreenRect& panel) {
  int rows = 0;
  for (int y = panel.y; y < panel.y + panel.height; ++y) {
    int bright = 0;
    for (int x = panel.x; x < panel.x + panel.width; ++x) {
      const uint8_t* p = window.pixel(x, y);
      if (p[0] > 200 && p[1] > 200 && p[2] > 200) ++bright;
    }
    if (bright >= 3) ++rows;
  }
  return rows;
}

class OsmesaDisplay : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ =
        std::make_unique<HeadlessDisplay>(900, std::getenv("TRACELAB_OSMESA_TALL") ? 1100 : 480);
    if (!window_->ready()) GTEST_SKIP() << "OSMesa gave no GL 3.3 core context";
    display_ = std::make_unique<display::ViewerDisplay>();
    scene_ = tests::load_scene(tests::scene_path("default.obj"));
    session_ = std::make_unique<ViewerSession>(viewer_settings(), false);
    session_->set_scene(scene_, tests::scene_path("default.obj"));
  }
  void TearDown() override {
    session_.reset();
    display_.reset();  // GL objects go while the context lives
    window_.reset();
  }

  std::unique_ptr<HeadlessDisplay> window_;
  std::unique_ptr<display::ViewerDisplay> display_;
  std::shared_ptr<const tracer::Scene> scene_;
  std::unique_ptr<ViewerSession> session_;
};

TEST_F(OsmesaDisplay, ImageAreaHoldsTheTracersFrameAndThePanelHoldsText) {
  window_->frames_until_complete(*session_, *display_);
  const auto& frame = session_->last_complete();
  ASSERT_TRUE(frame.has_value());
  // The window's image area is 900 - 390 by 480, rendered one texel per pixel.
  EXPECT_EQ(frame->image.width, 900 - display::kPanelWidth);
  EXPECT_EQ(frame->image.height, 480);
  tracer::RenderSettings same = session_->request();
  EXPECT_EQ(frame->image, tests::render_image(scene_, same))
      << "the viewer renders what render renders";
  EXPECT_EQ(display_->image_rect(), display_->layout().image_area);
  expect_image_area_shows(*window_, display_->image_rect(), frame->image, display_->settings);
  EXPECT_GT(text_rows_in(*window_, display_->layout().panel), 60);
  window_->dump("osmesa-display");
}

TEST_F(OsmesaDisplay, ExposureAndGammaMatchTheCpuTransform) {
  window_->frames_until_complete(*session_, *display_);
  display_->settings.exposure_stops = 1.0f;
  display_->settings.gamma = 1.8f;
  window_->frame(*session_, *display_, 10.0);
  expect_image_area_shows(*window_, display_->image_rect(), session_->last_complete()->image,
                          display_->settings);
}

TEST_F(OsmesaDisplay, HeatMapShowsTraversalCostFromBlackToWhite) {
  window_->frames_until_complete(*session_, *display_);
  display_->settings.heat_map = true;
  display_->settings.heat_channel = display::CostChannel::triangles;
  window_->frame(*session_, *display_, 10.0);
  const tracer::TraversalImage& costs = session_->shown_costs();
  const auto most = std::max_element(costs.triangles.begin(), costs.triangles.end());
  ASSERT_GT(*most, 0u);
  const size_t at = size_t(most - costs.triangles.begin());
  const display::ScreenRect& rect = display_->image_rect();
  const uint8_t* hottest = window_->pixel(rect.x + int(at % size_t(costs.width)),
                                          rect.y + int(at / size_t(costs.width)));
  EXPECT_GE(hottest[0], 250);  // the ramp's white end
  EXPECT_GE(hottest[1], 250);
  const auto cold = std::find(costs.triangles.begin(), costs.triangles.end(), 0u);
  ASSERT_NE(cold, costs.triangles.end()) << "no pixel missed the scene's box";
  const size_t c = size_t(cold - costs.triangles.begin());
  const uint8_t* coldest =
      window_->pixel(rect.x + int(c % size_t(costs.width)), rect.y + int(c / size_t(costs.width)));
  EXPECT_LE(coldest[0] + coldest[1] + coldest[2], 3);  // the ramp's black end
}

TEST_F(OsmesaDisplay, ResizeRendersAtTheNewSizeAndKeepsBothAreasRight) {
  window_->frames_until_complete(*session_, *display_);
  window_->resize(1100, 640);
  window_->frames_until_complete(*session_, *display_);
  const auto& frame = session_->last_complete();
  EXPECT_EQ(frame->image.width, 1100 - display::kPanelWidth);
  EXPECT_EQ(frame->image.height, 640);
  EXPECT_EQ(display_->layout().panel.height, 640);
  expect_image_area_shows(*window_, display_->image_rect(), frame->image, display_->settings);
  EXPECT_GT(text_rows_in(*window_, display_->layout().panel), 60);

  // A fixed resolution letterboxes into the area: centred, aspect kept.
  session_->follow_window = false;
  session_->settings.width = 200;
  session_->settings.height = 100;
  window_->frames_until_complete(*session_, *display_);
  const display::ScreenRect& rect = display_->image_rect();
  EXPECT_EQ(rect.width, 1100 - display::kPanelWidth);
  EXPECT_EQ(rect.height, (1100 - display::kPanelWidth) / 2);
  EXPECT_EQ(rect.y, (640 - rect.height) / 2);
}

// The panel's combos list exactly the tracer's tables, and the CLI takes every
// name the panel offers to the same pair of structure and scheduler.
TEST(ViewerPanel, OffersWhatTheCliAccepts) {
  const display::PanelChoices choices = display::panel_choices();
  ASSERT_EQ(choices.stages.size(), tracer::stage_presets().size());
  for (size_t i = 0; i < choices.stages.size(); ++i) {
    const tracer::StagePreset& preset = tracer::stage_presets()[i];
    EXPECT_EQ(choices.stages[i], preset.name);
    RenderOptions options;
    options.stage = choices.stages[i];
    const tracer::RenderSettings s = resolve_settings(options);
    EXPECT_EQ(s.acceleration, preset.acceleration);
    EXPECT_EQ(s.scheduler, preset.scheduler);
  }
  ASSERT_EQ(choices.structures.size(), tracer::acceleration_kinds().size());
  for (const std::string& name : choices.structures) {
    RenderOptions options;
    options.acceleration = name;
    EXPECT_EQ(resolve_settings(options).acceleration, name);
  }
  ASSERT_EQ(choices.schedulers.size(), tracer::scheduler_kinds().size());
  for (const std::string& name : choices.schedulers) {
    RenderOptions options;
    options.scheduler = name;
    EXPECT_EQ(resolve_settings(options).scheduler, name);
  }
  for (const std::string& mode : choices.build_modes) {
    RenderOptions options;
    options.build = mode;
    EXPECT_EQ(tracer::build_mode_name(resolve_settings(options).build), mode);
  }
  RenderOptions unknown;
  unknown.stage = "not-a-stage";
  EXPECT_THROW(resolve_settings(unknown), tracer::InputError);
}

// A setting changed in the session's struct (as the panel changes it) cancels
// the frame in flight and renders the new one; no window needed.
TEST(ViewerSession, ChangedSettingCancelsTheFrameAndRestarts) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  tracer::RenderSettings slow;
  slow.width = 400;
  slow.height = 300;
  slow.acceleration = "nested";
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

  session.settings.acceleration = "octree";
  session.settings.scheduler = "queue";
  session.settings.threads = 2;
  while (!session.current_frame_complete()) {
    session.update(0, 0, now += 0.001);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_GT(session.last_complete()->generation, slow_generation);
  EXPECT_EQ(session.last_complete()->settings.acceleration, "octree");
  EXPECT_EQ(session.progress().frames_completed, 1u) << "the slow frame ran to its end";
  EXPECT_EQ(session.last_complete()->image, tests::render_image(scene, session.request()));
}

}  // namespace
}  // namespace tracelab

namespace tracelab {
namespace {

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

}  // namespace
}  // namespace tracelab

namespace tracelab {
namespace {

namespace tests = tracer::tests;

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

// The cache of references in a directory of the test's own, so a reference
// cached by an earlier run never stands in for the one the test renders.
class PrivateCache {
 public:
  PrivateCache() { setenv("TRACELAB_CACHE_DIR", dir_.path().c_str(), 1); }
  ~PrivateCache() { unsetenv("TRACELAB_CACHE_DIR"); }
  const tests::TempDir& dir() const { return dir_; }

 private:
  tests::TempDir dir_;
};

tracer::RenderSettings tiny_view(int width, int height) {
  tracer::RenderSettings s;
  s.width = width;
  s.height = height;
  s.threads = 2;
  return s;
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
  session.settings.max_depth = 2;
  session.update(0, 0, now += 0.01);
  EXPECT_LE(session.passes(), 1) << "a setting changed and the passes stayed";
  update_until(session, now, [&] { return passes_done(session, 4); });
  EXPECT_EQ(session.request().max_depth, 2);
  expect_mean_of_passes(session, scene, 4);

  session.editable_camera().eye.x += 0.1f;
  session.camera_moved(now);
  session.update(0, 0, now += 0.01);
  EXPECT_LE(session.passes(), 1) << "the camera moved and the passes stayed";
  update_until(session, now, [&] { return passes_done(session, 4); });
  expect_mean_of_passes(session, scene, 4);

  session.accumulate = false;
  session.settings.max_depth = 3;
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
  session.settings.max_depth = 1;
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

// A reference the CLI cached for exactly this view is read, not rendered.
TEST(ViewerSession, ReadsTheReferenceTheCliCachedForThisView) {
  const PrivateCache cache;
  const std::string file = tests::scene_path("default.obj");
  const auto scene = tests::load_scene(file);
  ViewerSession session(tiny_view(16, 12), true);
  session.accumulate = false;
  session.set_scene(scene, file);
  double now = 0.0;
  update_until(session, now, [&] { return session.current_frame_complete(); });
  const tracer::RenderSettings reference = reference_settings(session.request(), *scene);
  tracer::FloatImage grey(16, 12);
  for (glm::vec3& c : grey.rgb) c = glm::vec3(0.25f);
  const std::string path = reference_path(file, reference);
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  tracer::write_pfm(grey, path);
  ViewerSession reader(tiny_view(16, 12), true);
  reader.accumulate = false;
  reader.set_scene(scene, file);
  update_until(reader, now, [&] {
    return reader.reference().cached() && !reader.accuracy_points().points().empty() &&
           reader.accuracy_points().points()[0].error.has_value();
  });
  EXPECT_EQ(reader.reference().samples_per_pixel(), kReferenceSpp);
  const tracer::ImageError want = tracer::measure_error(
      tracer::to_display(reader.last_complete()->image), tracer::to_display(grey));
  EXPECT_EQ(reader.accuracy_points().points()[0].error->rmse, want.rmse);
}

// The chart's bookkeeping: measured against the reference of its view,
// replaced when the same frame comes again (the faster time stays), other
// views dropped, the Pareto front fastest first with falling error.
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
  EXPECT_TRUE(points.points().empty()) << "points of another view stayed";
}

// The panel draws the chart: once a point has its error, its dot (the
// configuration on screen's orange) is in the panel.
TEST(ViewerPanel, SpeedVsAccuracyChartDrawsTheMeasuredPoint) {
  const PrivateCache cache;
  HeadlessDisplay window(800, 800);
  if (!window.ready()) GTEST_SKIP() << "OSMesa gave no GL 3.3 core context";
  auto display = std::make_unique<display::ViewerDisplay>();
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  {
    ViewerSession session(tiny_view(16, 12), true);
    session.accumulate = false;
    session.set_scene(scene, tests::scene_path("default.obj"));
    const auto start = std::chrono::steady_clock::now();
    double now = 0.0;
    while (session.accuracy_points().points().empty() ||
           !session.accuracy_points().points()[0].error) {
      window.frame(session, *display, now += 0.016);
      ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(120));
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    window.frame(session, *display, now += 0.016);
    window.frame(session, *display, now += 0.016);
    window.dump("speed_vs_accuracy");
    long orange = 0;
    for (int y = 0; y < window.height(); ++y)
      for (int x = 0; x < display::kPanelWidth; ++x) {
        const uint8_t* p = window.pixel(x, y);
        if (p[0] == 255 && p[1] == 150 && p[2] == 30) ++orange;
      }
    EXPECT_GT(orange, 10) << "no point of the configuration on screen in the chart";
  }
  display.reset();
}

}  // namespace
}  // namespace tracelab
