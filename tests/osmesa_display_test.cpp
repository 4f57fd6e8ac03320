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
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include "app/display/gl_api.h"  // first: the GL prototypes, before osmesa.h includes gl.h
#include "app/display/inspector_panel.h"
#include "app/display/viewer_display.h"
#include "app/display/viewer_panel.h"
#include "app/io/reference_images.h"
#include "app/viewer/frame_comparison.h"
#include "app/viewer/image_difference.h"
#include "app/viewer/viewer_session.h"
#include "tests/test_scenes.h"
#include "tracer/base/error.h"
#include "tracer/geometry/camera.h"
#include "tracer/render/pixel_inspection.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

namespace tests = tracer::tests;
using tests::PrivateCache;
using tests::tiny_view;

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
  display::PanelActions frame(ViewerSession& session, display::ViewerDisplay& display, double now,
                              const display::PanelStatus& status = {}) {
    const display::WindowLayout layout =
        display::layout_window(width_, height_, std::min(display::kPanelWidth, width_ / 2));
    const ViewerSession::Update update =
        session.update(layout.image_area.width, layout.image_area.height, now);
    session.record_upload_ms(display.upload(session, update));
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width_), float(height_));
    io.DeltaTime = 1.0f / 60.0f;
    const display::PanelActions actions = display.draw(session, width_, height_, status);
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
// The image area shows `shown` byte for byte (the shader maps nothing:
// tone mapping is the CPU's, app/display/toned_frame.h).
void expect_image_area_shows(const HeadlessDisplay& window, const display::ScreenRect& rect,
                             const tracer::Image& traced) {
  ASSERT_EQ(rect.width, traced.width);
  ASSERT_EQ(rect.height, traced.height);
  long wrong = 0;
  for (int y = 0; y < traced.height; ++y)
    for (int x = 0; x < traced.width; ++x) {
      const uint8_t* shown = window.pixel(rect.x + x, rect.y + y);
      const uint8_t* want = traced.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        if (shown[c] != want[c]) {
          if (wrong++ < 5)
            ADD_FAILURE() << "pixel (" << x << ", " << y << ") channel " << c << ": shown "
                          << int(shown[c]) << ", expected " << int(want[c]);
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
  expect_image_area_shows(*window_, display_->image_rect(), frame->image);
  EXPECT_GT(text_rows_in(*window_, display_->layout().panel), 60);
  window_->dump("osmesa-display");
}

// The CPU side of the display's tone mapping (no GL): rows of a frame in
// flight are mapped from their bytes, a whole frame from its radiance, and a
// new tone maps everything again.
TEST(TonedFrame, RowsFromBytesUntilTheFrameHasItsRadiance) {
  tracer::FloatImage linear(4, 3);
  for (size_t i = 0; i < linear.rgb.size(); ++i) linear.rgb[i] = glm::vec3(0.07f * float(i));
  const tracer::Image traced = tracer::tone_map(linear, {});
  const tracer::ToneMapping tone{1.0f, tracer::ToneCurve::filmic, 2.2f};
  display::TonedFrame toned;
  auto rows = toned.update(traced, nullptr, tone, display::TonedFrame::Rows{1, 2});
  ASSERT_TRUE(rows.has_value());
  EXPECT_EQ(rows->y0, 0) << "the first call maps the whole frame";
  EXPECT_EQ(rows->y1, 3);
  EXPECT_EQ(toned.image(), display::tone_map_bytes(traced, tone));
  rows = toned.update(traced, &linear, tone, display::TonedFrame::Rows{0, 3});
  EXPECT_EQ(toned.image(), tracer::tone_map(linear, tone));
  EXPECT_NE(toned.image(), display::tone_map_bytes(traced, tone)) << "bytes lose precision";
  EXPECT_FALSE(toned.update(traced, &linear, tone, std::nullopt).has_value());
  const tracer::ToneMapping darker{-1.0f, tracer::ToneCurve::none, 2.2f};
  rows = toned.update(traced, &linear, darker, std::nullopt);
  ASSERT_TRUE(rows.has_value());
  EXPECT_EQ(toned.image(), tracer::tone_map(linear, darker));
  EXPECT_EQ(display::tone_map_bytes(traced, {}), traced);
}

// The screen shows the frame's radiance tone mapped on the CPU: the bytes
// `render --exposure 1 --tonemap filmic --gamma 1.8` writes (tone_map of the
// same linear image), and what a screenshot saves; back to the traced bytes
// with the defaults.
TEST_F(OsmesaDisplay, ToneMappingShowsWhatRenderWrites) {
  session_->accumulate = false;  // the screen keeps the frame's own radiance
  window_->frames_until_complete(*session_, *display_);
  const auto& frame = session_->last_complete();
  ASSERT_TRUE(frame.has_value());
  for (const tracer::ToneMapping& tone :
       {tracer::ToneMapping{1.0f, tracer::ToneCurve::none, 1.8f},
        tracer::ToneMapping{1.0f, tracer::ToneCurve::filmic, 1.8f},
        tracer::ToneMapping{-2.0f, tracer::ToneCurve::filmic, 2.2f}}) {
    display_->settings.tone = tone;
    window_->frame(*session_, *display_, 10.0);
    const tracer::Image want = tracer::tone_map(frame->linear, tone);
    EXPECT_NE(want, frame->image) << "the settings change nothing";
    EXPECT_EQ(session_->screenshot_image(tone), want);
    expect_image_area_shows(*window_, display_->image_rect(), want);
  }
  display_->settings.tone = {};
  window_->frame(*session_, *display_, 11.0);
  expect_image_area_shows(*window_, display_->image_rect(), frame->image);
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
  expect_image_area_shows(*window_, display_->image_rect(), frame->image);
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

// B for the A/B tests: a copy of the frame on screen, of its view, that the
// test then alters where it wants a difference.
PinnedFrame pinned_copy(const ViewerSession& session, tracer::Image image) {
  PinnedFrame b;
  b.image = std::move(image);
  b.label = "test";
  b.view = view_of(session.request());
  b.scene_path = session.scene_path();
  b.scene = session.scene();
  return b;
}

// Rows at the image's top hold the comparison's labels (ImGui draws them
// over the image); the pixel checks start below them.
constexpr int kLabelRows = 30;

// The difference view shows the CPU's false colours exactly: B differs from
// A at two known pixels, by 60 and by 30 in one channel, so on the "max"
// scale the first is the ramp's top and everything else its bottom but the
// second.
TEST_F(OsmesaDisplay, DifferenceViewShowsTheFalseColourOfAKnownDifference) {
  session_->accumulate = false;  // A stays the frame B was copied from
  window_->frames_until_complete(*session_, *display_);
  const tracer::Image& a = session_->shown_image();
  tracer::Image b = a;
  const auto alter = [&](int x, int y, int by) {
    uint8_t& green = b.pixel(x, y)[1];
    green = uint8_t(green >= by ? green - by : green + by);
  };
  alter(200, 240, 60);
  alter(300, 100, 30);
  FrameComparison& comparison = display_->comparison();
  comparison.pin(pinned_copy(*session_, b));
  comparison.source = CompareSource::pinned;
  comparison.mode = CompareMode::difference;
  window_->frame(*session_, *display_, 10.0);
  window_->frame(*session_, *display_, 10.016);
  window_->dump("osmesa-difference");
  ASSERT_TRUE(comparison.comparable()) << comparison.reason();
  EXPECT_NEAR(comparison.shown_scale(), 60.0f / 255.0f, 1e-6f);
  const display::ScreenRect& rect = display_->image_rect();
  ASSERT_EQ(rect.width, a.width);
  const tracer::Image& colours = comparison.difference_colours();
  long wrong = 0;
  for (int y = kLabelRows; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (!std::equal(colours.pixel(x, y), colours.pixel(x, y) + 3,
                      window_->pixel(rect.x + x, rect.y + y)))
        ++wrong;
  EXPECT_EQ(wrong, 0) << "the screen is not the false-colour difference";
  const auto shown = [&](int x, int y) {
    const uint8_t* p = window_->pixel(rect.x + x, rect.y + y);
    return std::array<uint8_t, 3>{p[0], p[1], p[2]};
  };
  EXPECT_EQ(shown(200, 240), ramp_colour(1.0f));
  EXPECT_EQ(shown(300, 100), ramp_colour(30.0f / 60.0f));
  EXPECT_EQ(shown(201, 240), ramp_colour(0.0f));
  EXPECT_EQ(shown(10, 400), ramp_colour(0.0f));
  EXPECT_GT(text_rows_in(*window_, display_->layout().panel), 60);
}

// Split: A's pixels left of the divider, B's right of it, exactly; a pinned
// B of another view is not compared, and A shows alone.
TEST_F(OsmesaDisplay, SplitShowsALeftOfTheDividerAndBRightOfIt) {
  session_->accumulate = false;  // A stays the frame B was copied from
  window_->frames_until_complete(*session_, *display_);
  const tracer::Image a = session_->shown_image();
  tracer::Image b = a;
  for (size_t i = 0; i < b.rgba.size(); ++i)
    if (i % 4 != 3) b.rgba[i] = uint8_t(255 - b.rgba[i]);  // the negative: differs everywhere
  FrameComparison& comparison = display_->comparison();
  comparison.pin(pinned_copy(*session_, b));
  comparison.source = CompareSource::pinned;
  comparison.mode = CompareMode::split;
  const display::ScreenRect& rect = display_->image_rect();
  for (const float split : {0.5f, 0.25f}) {
    comparison.split = split;
    window_->frame(*session_, *display_, 10.0);
    window_->frame(*session_, *display_, 10.016);
    window_->dump("osmesa-split");
    ASSERT_TRUE(comparison.comparable()) << comparison.reason();
    const int divider = display::split_pixel(split, rect);
    EXPECT_EQ(divider, int(std::lround(split * float(rect.width))));
    long wrong_left = 0, wrong_right = 0;
    for (int y = kLabelRows; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        if (std::abs(x - divider) <= 2) continue;  // the divider's line
        const tracer::Image& want = x < divider ? a : b;
        if (!std::equal(want.pixel(x, y), want.pixel(x, y) + 3,
                        window_->pixel(rect.x + x, rect.y + y)))
          ++(x < divider ? wrong_left : wrong_right);
      }
    EXPECT_EQ(wrong_left, 0) << "left of the divider is not A (split " << split << ")";
    EXPECT_EQ(wrong_right, 0) << "right of the divider is not B (split " << split << ")";
  }

  session_->editable_camera().eye.x += 0.3f;
  window_->frames_until_complete(*session_, *display_);
  EXPECT_FALSE(comparison.comparable());
  EXPECT_NE(comparison.reason().find("another camera"), std::string::npos) << comparison.reason();
  const tracer::Image& moved = session_->shown_image();
  long not_a = 0;
  for (int y = kLabelRows; y < moved.height; ++y)
    for (int x = 0; x < moved.width; ++x)
      if (!std::equal(moved.pixel(x, y), moved.pixel(x, y) + 3,
                      window_->pixel(rect.x + x, rect.y + y)))
        ++not_a;
  EXPECT_EQ(not_a, 0) << "a pair that does not compare shows A alone";
}

// The mouse and the key, as ImGui sees them: a left press on the divider
// drags it, one elsewhere does not; Tab shows B whole, and Tab again A.
TEST_F(OsmesaDisplay, LeftDragMovesTheDividerAndTabFlipsAAndB) {
  session_->accumulate = false;
  window_->frames_until_complete(*session_, *display_);
  const tracer::Image a = session_->shown_image();
  tracer::Image b = a;
  for (size_t i = 0; i < b.rgba.size(); ++i)
    if (i % 4 != 3) b.rgba[i] = uint8_t(255 - b.rgba[i]);
  FrameComparison& comparison = display_->comparison();
  comparison.pin(pinned_copy(*session_, b));
  comparison.source = CompareSource::pinned;
  comparison.mode = CompareMode::split;
  comparison.split = 0.5f;
  const display::ScreenRect rect = display_->image_rect();
  ImGuiIO& io = ImGui::GetIO();
  double now = 10.0;
  const auto mouse = [&](float share, bool down) {
    io.MousePos =
        ImVec2(float(rect.x) + share * float(rect.width), float(rect.y + rect.height / 2));
    io.MouseDown[0] = down;
    window_->frame(*session_, *display_, now += 0.016);
  };
  mouse(0.5f, false);
  mouse(0.5f, true);  // press on the divider
  mouse(0.4f, true);
  mouse(0.25f, true);
  mouse(0.25f, false);
  EXPECT_NEAR(comparison.split, 0.25f, 1.0f / float(rect.width));
  mouse(0.8f, true);  // a press away from it leaves it where it is
  mouse(0.6f, true);
  mouse(0.6f, false);
  EXPECT_NEAR(comparison.split, 0.25f, 1.0f / float(rect.width));

  constexpr int kTab = 9;  // any index: the platform backend would map GLFW's
  io.KeyMap[ImGuiKey_Tab] = kTab;
  const auto tab = [&] {
    io.KeysDown[kTab] = true;
    window_->frame(*session_, *display_, now += 0.016);
    io.KeysDown[kTab] = false;
    window_->frame(*session_, *display_, now += 0.016);
  };
  const auto shows = [&](const tracer::Image& image) {
    long wrong = 0;
    for (int y = kLabelRows; y < image.height; y += 7)
      for (int x = 0; x < image.width; x += 5)
        if (!std::equal(image.pixel(x, y), image.pixel(x, y) + 3,
                        window_->pixel(rect.x + x, rect.y + y)))
          ++wrong;
    return wrong == 0;
  };
  tab();
  EXPECT_EQ(comparison.mode, CompareMode::toggle);
  EXPECT_TRUE(comparison.showing_b);
  EXPECT_TRUE(shows(b)) << "Tab shows B whole";
  tab();
  EXPECT_FALSE(comparison.showing_b);
  EXPECT_TRUE(shows(a)) << "Tab again shows A";
  io.KeyMap[ImGuiKey_Tab] = -1;
}

// Pixels of exactly this colour in rect.
long count_colour(const HeadlessDisplay& window, const display::ScreenRect& rect,
                  const display::Colour& c) {
  long n = 0;
  for (int y = rect.y; y < rect.y + rect.height; ++y)
    for (int x = rect.x; x < rect.x + rect.width; ++x) {
      const uint8_t* p = window.pixel(x, y);
      if (p[0] == c.r && p[1] == c.g && p[2] == c.b) ++n;
    }
  return n;
}

// The BVH overlay: the root's 12 edges, projected with the frame's camera,
// are drawn in the root's depth colour where they project; off, that colour
// is nowhere on the image.
TEST_F(OsmesaDisplay, BvhOverlayDrawsTheRootsEdgesWhereTheyProject) {
  session_->settings.accel = "sah";
  window_->frames_until_complete(*session_, *display_);
  const display::ScreenRect rect = display_->image_rect();
  const display::Colour root = display::depth_colour(0, 0, 0);
  EXPECT_EQ(count_colour(*window_, rect, root), 0) << "the overlay's colour with the overlay off";

  display_->see_why.overlay.boxes = true;
  display_->see_why.overlay.min_depth = 0;
  display_->see_why.overlay.max_depth = 0;
  window_->frame(*session_, *display_, 10.0);  // starts the listing
  display_->see_why.tree.wait();
  window_->frame(*session_, *display_, 10.1);
  ASSERT_TRUE(display_->see_why.tree.has_tree());
  ASSERT_FALSE(display_->see_why.tree.boxes().boxes.empty());
  window_->dump("osmesa-overlay");
  const tracer::RenderSettings& frame = session_->request();
  const tracer::Camera camera(session_->shown_camera(), frame.width, frame.height);
  const glm::mat4 m = camera.world_to_clip(1e-3f);
  const tracer::Aabb box = display_->see_why.tree.boxes().boxes[0].box;
  int visible = 0, found = 0;
  for (int from = 0; from < 8; ++from)
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (from & bit) continue;
      const auto corner = [&](int b) {
        return glm::vec3(b & 1 ? box.hi.x : box.lo.x, b & 2 ? box.hi.y : box.lo.y,
                         b & 4 ? box.hi.z : box.lo.z);
      };
      const glm::vec4 clip = m * glm::vec4(0.5f * (corner(from) + corner(from | bit)), 1.0f);
      if (clip.w <= 0.0f || clip.z < -clip.w) continue;
      const float px = (clip.x / clip.w + 1.0f) * 0.5f * float(rect.width);
      const float py = (1.0f - clip.y / clip.w) * 0.5f * float(rect.height);
      if (px < 2 || py < 2 || px > float(rect.width - 3) || py > float(rect.height - 3)) continue;
      ++visible;
      const display::ScreenRect near{rect.x + int(px) - 2, rect.y + int(py) - 2, 5, 5};
      if (count_colour(*window_, near, root) > 0) ++found;
    }
  ASSERT_GE(visible, 3) << "the root's edges should be on screen";
  EXPECT_EQ(found, visible) << "edges whose midpoint shows no line";
  EXPECT_GT(count_colour(*window_, rect, root), 200);

  display_->see_why.overlay.boxes = false;
  window_->frame(*session_, *display_, 10.2);
  EXPECT_EQ(count_colour(*window_, rect, root), 0);
}

// A click on the image inspects the pixel under it: the inspection is that
// pixel's (what tracelab inspect computes), the Inspector window draws its
// table over the image, and the marker's green sits on the pixel.
TEST_F(OsmesaDisplay, ClickInspectsThePixelDrawsTheTableAndMarksIt) {
  window_->frames_until_complete(*session_, *display_);
  const display::ScreenRect rect = display_->image_rect();
  EXPECT_EQ(count_colour(*window_, rect, display::kMarkerColour), 0);
  EXPECT_FALSE(display_->inspect_at(*session_, rect.x - 5.0, rect.y + 5.0)) << "on the panel";
  const double wx = rect.x + 150.25, wy = rect.y + 320.75;  // below the Inspector
  ASSERT_TRUE(display_->inspect_at(*session_, wx, wy));
  EXPECT_TRUE(display_->see_why.inspector.busy());
  window_->frame(*session_, *display_, 10.0);  // "inspecting..."
  display_->see_why.inspector.wait();
  window_->frame(*session_, *display_, 10.1);
  window_->frame(*session_, *display_, 10.2);
  window_->frame(*session_, *display_, 10.3);
  window_->dump("osmesa-inspector");
  const auto& result = display_->see_why.inspector.result();
  ASSERT_TRUE(result.has_value()) << display_->see_why.inspector.error();
  EXPECT_EQ(result->x, 150);  // one texel per pixel
  EXPECT_EQ(result->y, 320);
  EXPECT_EQ(result->settings, session_->request());
  const tracer::PixelInspection direct =
      tracer::inspect_pixel(scene_, session_->request(), 150, 320);
  ASSERT_EQ(result->tree.rays().size(), direct.tree.rays().size());
  ASSERT_EQ(result->structures.size(), tracer::accel_kinds().size());
  ASSERT_NE(result->current(), nullptr);
  EXPECT_EQ(result->current()->rays[0].visited, direct.current()->rays[0].visited);
  EXPECT_EQ(result->current()->rays[0].visited.at(0), 0u) << "the root is visited first";

  const display::ScreenRect around{int(wx) - 16, int(wy) - 16, 33, 33};
  EXPECT_GT(count_colour(*window_, around, display::kMarkerColour), 20);
  // The Inspector window: ImGui's dark window over the image's top, with a
  // line of text per ray of the table and a few more.
  const display::ScreenRect inspector{rect.x + 8, rect.y + 8, std::min(rect.width - 16, 900), 270};
  EXPECT_GT(text_rows_in(*window_, inspector), 30);

  display_->see_why.inspector.clear();
  window_->frame(*session_, *display_, 10.4);
  EXPECT_EQ(count_colour(*window_, rect, display::kMarkerColour), 0);
}

// The panel draws the chart: once a point has its error, its dot (the
// configuration on screen's orange) is in the panel.
TEST(ViewerPanel, SpeedVsAccuracyChartDrawsTheMeasuredPoint) {
  const PrivateCache cache;
  // Tall enough for the chart above the A/B controls without scrolling.
  HeadlessDisplay window(800, 1100);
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

// The lines that come and go at the top (what a screenshot saved, or why
// not) keep their place: the Stage section below does not move by a pixel
// when they appear, however long the paths, so a click lands where the
// user aimed.
TEST(ViewerPanel, SavedLinesDoNotMoveTheControlsBelow) {
  const PrivateCache cache;
  HeadlessDisplay window(800, 800);
  if (!window.ready()) GTEST_SKIP() << "OSMesa gave no GL 3.3 core context";
  auto display = std::make_unique<display::ViewerDisplay>();
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  {
    ViewerSession session(tiny_view(16, 12), true);
    session.accumulate = false;
    session.set_scene(scene, tests::scene_path("default.obj"));
    window.frames_until_complete(session, *display);
    // The Stage section's rows: below the top lines, above what the
    // reference's progress changes.
    const int top = 100, bottom = 300;
    const auto band = [&] {
      std::vector<uint8_t> pixels;
      for (int y = top; y < bottom; ++y)
        pixels.insert(pixels.end(), window.pixel(0, y), window.pixel(display::kPanelWidth, y));
      return pixels;
    };
    double now = 100.0;
    window.frame(session, *display, now += 0.016);
    window.frame(session, *display, now += 0.016);
    const std::vector<uint8_t> before = band();
    display::PanelStatus saved;
    const std::string folder = "/a/folder/deep/enough/that/the/path/needs/more/than/one/line/";
    saved.screenshot_message = "saved " + folder +
                               "tracelab-default-octree-20261216-101010.png\n"
                               "saved " +
                               folder + "tracelab-default-octree-20261216-101010-window.png";
    window.frame(session, *display, now += 0.016, saved);
    window.frame(session, *display, now += 0.016, saved);
    window.dump("saved_lines");
    EXPECT_TRUE(band() == before) << "the Stage section moved when the saved lines appeared";
    saved.screenshot_message = "one line\nand\nthree more\nlines";
    window.frame(session, *display, now += 0.016, saved);
    window.frame(session, *display, now += 0.016, saved);
    EXPECT_TRUE(band() == before) << "more lines than the panel keeps moved the Stage section";
  }
  display.reset();
}

}  // namespace
}  // namespace tracelab
