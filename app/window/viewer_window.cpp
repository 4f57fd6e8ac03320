#include "app/window/viewer_window.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/display/display_error.h"
#include "app/display/viewer_display.h"
#include "app/display/window_capture.h"
#include "app/viewer/draw_rate.h"
#include "app/viewer/orbit_camera.h"
#include "tracer/base/error.h"
#include "tracer/image/image.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

constexpr double kBusyFrameSeconds = 1.0 / 40.0;  // UI redraw pace while a frame renders
constexpr double kIdleWaitSeconds = 0.5;          // wake up this often when nothing happens
constexpr int kSettleFrames = 3;                  // ImGui needs a few frames after an input
constexpr float kOrbitRadiansPerPixel = 0.006f;

std::string glfw_error_text;  // the last GLFW error, for messages

void remember_glfw_error(int, const char* description) { glfw_error_text = description; }

bool init_glfw() {
  glfwSetErrorCallback(remember_glfw_error);
  return glfwInit() == GLFW_TRUE;
}

// What the callbacks share with the loop.
struct WindowInput {
  ViewerSession* session = nullptr;
  bool event_seen = false;
  bool screenshot_key = false;
  double scroll = 0.0;
};

WindowInput& input_of(GLFWwindow* window) {
  return *static_cast<WindowInput*>(glfwGetWindowUserPointer(window));
}

// Installed before ImGui's backend, which chains to them after its own.
void install_callbacks(GLFWwindow* window) {
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
    input_of(w).event_seen = true;
    if (!ImGui::GetIO().WantCaptureMouse) input_of(w).scroll += dy;
  });
  glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
    input_of(w).event_seen = true;
    if (count > 0) input_of(w).session->open_scene(paths[0]);
  });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    input_of(w).event_seen = true;
    if (key == GLFW_KEY_F12 && action == GLFW_PRESS) input_of(w).screenshot_key = true;
  });
  glfwSetCursorPosCallback(window,
                           [](GLFWwindow* w, double, double) { input_of(w).event_seen = true; });
  glfwSetMouseButtonCallback(window,
                             [](GLFWwindow* w, int, int, int) { input_of(w).event_seen = true; });
  glfwSetFramebufferSizeCallback(window,
                                 [](GLFWwindow* w, int, int) { input_of(w).event_seen = true; });
  glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { input_of(w).event_seen = true; });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int) { input_of(w).event_seen = true; });
}

// Right drag orbits, middle drag pans, the wheel zooms, WASD/QE fly; nothing
// while ImGui wants the mouse or the keyboard. Returns true if the camera moved.
class CameraControls {
 public:
  bool apply(GLFWwindow* window, ViewerSession& session, WindowInput& input, double dt,
             int area_height) {
    const ImGuiIO& io = ImGui::GetIO();
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    const double dx = x - last_x_, dy = y - last_y_;
    last_x_ = x;
    last_y_ = y;
    bool moved = false;
    const bool right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    const bool middle = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    // A drag belongs to the camera only if it started outside ImGui.
    if (!dragging_ && (right || middle) && !io.WantCaptureMouse) dragging_ = true;
    if (!right && !middle) dragging_ = false;
    if (dragging_ && (dx != 0.0 || dy != 0.0)) {
      if (right)
        orbit(session.editable_camera(), float(dx) * kOrbitRadiansPerPixel,
              float(dy) * kOrbitRadiansPerPixel);
      else
        pan(session.editable_camera(), float(dx / std::max(area_height, 1)),
            float(dy / std::max(area_height, 1)));
      moved = true;
    }
    if (input.scroll != 0.0) {
      zoom(session.editable_camera(), float(input.scroll));
      input.scroll = 0.0;
      moved = true;
    }
    if (!io.WantCaptureKeyboard) {
      const auto held = [&](int key) {
        return glfwGetKey(window, key) == GLFW_PRESS ? 1.0f : 0.0f;
      };
      const float forward = held(GLFW_KEY_W) - held(GLFW_KEY_S);
      const float right_axis = held(GLFW_KEY_D) - held(GLFW_KEY_A);
      const float up = held(GLFW_KEY_E) - held(GLFW_KEY_Q);
      if (forward != 0.0f || right_axis != 0.0f || up != 0.0f) {
        const tracer::Scene* scene = session.scene();
        const float size = scene ? glm::length(scene->bounds().extent()) : 1.0f;
        const bool fast = held(GLFW_KEY_LEFT_SHIFT) + held(GLFW_KEY_RIGHT_SHIFT) > 0.0f;
        tracer::CameraSettings& camera = session.editable_camera();
        const float step = fly_speed(camera, size, fast) * float(std::min(dt, 0.1));
        fly(camera, forward * step, right_axis * step, up * step);
        moved = true;
      }
    }
    return moved;
  }
  bool dragging() const { return dragging_; }

 private:
  bool dragging_ = false;
  double last_x_ = 0.0, last_y_ = 0.0;
};

std::string window_title(const ViewerSession& session) {
  return "tracelab - " + session.scene_path();
}

// A left click on the image (pressed and released within a few pixels,
// pressed outside ImGui) inspects the pixel under it.
class ClickInspector {
 public:
  bool apply(GLFWwindow* window, ViewerSession& session, display::ViewerDisplay& viewer) {
    const bool down = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    bool inspected = false;
    if (down && !was_down_) {
      pressed_outside_imgui_ = !ImGui::GetIO().WantCaptureMouse;
      press_x_ = x;
      press_y_ = y;
    } else if (!down && was_down_ && pressed_outside_imgui_) {
      const bool still =
          std::abs(x - press_x_) <= kClickSlop && std::abs(y - press_y_) <= kClickSlop;
      if (still) inspected = viewer.inspect_at(session, x, y);
    }
    was_down_ = down;
    return inspected;
  }

 private:
  static constexpr double kClickSlop = 3.0;  // pixels the cursor may move in a click
  bool was_down_ = false;
  bool pressed_outside_imgui_ = false;
  double press_x_ = 0.0, press_y_ = 0.0;
};

void save_png(const tracer::Image& image, const std::string& path, std::string& message) {
  try {
    tracer::write_png(image, path);
    // The whole path: the panel's "saved" line must say where, whatever the cwd.
    std::error_code error;
    const std::filesystem::path absolute = std::filesystem::absolute(path, error);
    message += (message.empty() ? "saved " : "\nsaved ") + (error ? path : absolute.string());
  } catch (const tracer::InputError& e) {
    message += (message.empty() ? "" : "\n") + std::string(e.what());
  }
}

struct GlfwLibrary {
  ~GlfwLibrary() { glfwTerminate(); }
};

struct GlfwWindow {
  GLFWwindow* window = nullptr;
  ~GlfwWindow() {
    if (window) glfwDestroyWindow(window);
  }
};

struct ImGuiContextGuard {
  bool glfw = false, opengl = false;
  ~ImGuiContextGuard() {
    if (opengl) ImGui_ImplOpenGL3_Shutdown();
    if (glfw) ImGui_ImplGlfw_Shutdown();
    if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  }
};

}  // namespace

std::string display_unavailable_reason() {
  if (init_glfw()) return "";
  return glfw_error_text.empty() ? "GLFW could not start" : glfw_error_text;
}

int run_viewer_window(ViewerSession& session, const WindowOptions& options) {
  if (!init_glfw()) throw display::DisplayError(glfw_error_text);
  GlfwLibrary glfw;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  GlfwWindow owner;
  owner.window = glfwCreateWindow(options.width, options.height, window_title(session).c_str(),
                                  nullptr, nullptr);
  if (!owner.window) throw display::DisplayError("no OpenGL 3.3 core window: " + glfw_error_text);
  GLFWwindow* window = owner.window;
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);  // the loop paces itself; vsync would block the UI thread

  WindowInput input;
  input.session = &session;
  glfwSetWindowUserPointer(window, &input);
  install_callbacks(window);

  ImGuiContextGuard imgui;
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the panel's place is fixed: nothing to remember
  display::style_viewer_panel();
  imgui.glfw = ImGui_ImplGlfw_InitForOpenGL(window, true);
  imgui.opengl = ImGui_ImplOpenGL3_Init("#version 330 core");
  if (!imgui.glfw || !imgui.opengl)
    throw display::DisplayError("ImGui's GLFW/OpenGL3 backends did not start");

  display::ViewerDisplay viewer;
  viewer.comparison().mode = options.compare;
  viewer.comparison().showing_b = options.compare_showing_b;
  viewer.settings.tone = options.tone;
  if (options.overlay_depth) {
    viewer.see_why.overlay.boxes = true;
    viewer.see_why.overlay.min_depth = options.overlay_depth->first;
    viewer.see_why.overlay.max_depth = options.overlay_depth->second;
  }
  bool inspect_pending = options.inspect.has_value();
  CameraControls camera;
  ClickInspector click;
  DrawRate draw_rate;
  display::PanelStatus status;
  bool screenshot_pending = false;
  bool window_shot_pending = false;
  std::string window_shot_path;
  int redraw_frames = kSettleFrames;
  int frames_done = 0;
  int ready_draws = 0;  // draws since the scripted run had all it waits for
  double last_draw = -1.0;
  double last_time = glfwGetTime();
  const double start_time = last_time;
  long draws = 0;
  const bool scripted = options.frames > 0;

  while (!glfwWindowShouldClose(window)) {
    const bool busy = session.progress().busy || session.loading_scene() || scripted ||
                      viewer.see_why.inspector.busy() || viewer.see_why.tree.listing();
    // While a frame renders every draw waits for the busy pace, settle
    // frames too: rows and finished frames each asked for kSettleFrames
    // unpaced draws, and scripted runs drew 50-67 times a second.
    if ((redraw_frames > 0 || camera.dragging()) && !busy)
      glfwPollEvents();
    else if (busy)
      glfwWaitEventsTimeout(std::max(0.001, kBusyFrameSeconds - (glfwGetTime() - last_draw)));
    else
      glfwWaitEventsTimeout(kIdleWaitSeconds);

    const double now = glfwGetTime();
    const double dt = now - last_time;
    last_time = now;
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    if (width <= 0 || height <= 0) continue;  // minimised
    const display::WindowLayout layout =
        display::layout_window(width, height, std::min(display::kPanelWidth, width / 2));

    if (!scripted && camera.apply(window, session, input, dt, layout.image_area.height)) {
      session.camera_moved(now);
      input.event_seen = true;
    }
    if (!scripted && click.apply(window, session, viewer)) input.event_seen = true;
    const ViewerSession::Update update =
        session.update(layout.image_area.width, layout.image_area.height, now);
    if (update.scene_changed) glfwSetWindowTitle(window, window_title(session).c_str());
    session.record_upload_ms(viewer.upload(session, update));

    if (input.screenshot_key) {
      input.screenshot_key = false;
      screenshot_pending = true;
    }
    if (screenshot_pending && session.current_frame_complete()) {
      screenshot_pending = false;
      status.screenshot_message.clear();
      const std::string stamp = ViewerSession::screenshot_stamp();
      save_png(session.screenshot_image(viewer.settings.tone), session.screenshot_name("", stamp),
               status.screenshot_message);
      window_shot_pending = true;
      window_shot_path = session.screenshot_name("-window", stamp);
    }
    if (scripted && update.frame_finished) {
      if (!session.render_error().empty()) {
        std::fprintf(stderr, "tracelab view: %s\n", session.render_error().c_str());
        return 1;
      }
      if (options.accumulate)
        frames_done = session.current_frame_complete() ? session.passes() : 0;
      else if (session.current_frame_complete() && ++frames_done < options.frames)
        session.restart(now);
    }
    // With --accumulate the chart needs an error: the reference's first pass;
    // --compare needs it too, and the comparison of the frame with it.
    const bool compared = options.compare == CompareMode::off || viewer.comparison().comparable() ||
                          !session.reference().error().empty();
    const bool reference_ready = (!options.accumulate && options.compare == CompareMode::off) ||
                                 session.reference().samples_per_pixel() > 0 ||
                                 !session.reference().error().empty();
    // --inspect: the pixel of the first complete frame, whose inspection and
    // the boxes of --overlay-depth must be in before the shots.
    if (scripted && inspect_pending && session.current_frame_complete()) {
      inspect_pending = false;
      viewer.inspect_pixel(session, options.inspect->first, options.inspect->second);
    }
    const bool see_why_ready = !inspect_pending && !viewer.see_why.inspector.busy() &&
                               !viewer.see_why.tree.listing() &&
                               !(options.overlay_depth && viewer.see_why.tree.version() == 0);
    const bool scripted_ready =
        scripted && frames_done >= options.frames && reference_ready && compared && see_why_ready;
    // ImGui sizes a window that grew (the comparison's rows, the inspector)
    // on the next draws: the shots wait for them.
    const bool scripted_done = scripted_ready && ready_draws >= kSettleFrames;

    const bool changed = input.event_seen || update.rows || update.frame_finished ||
                         update.accuracy_changed || update.scene_changed || window_shot_pending ||
                         scripted_ready;
    input.event_seen = false;
    if (changed) redraw_frames = std::max(redraw_frames, kSettleFrames);
    const bool paced = now - last_draw >= kBusyFrameSeconds;
    // While a frame renders, redraw at the busy pace for the progress bar.
    if (busy && paced) redraw_frames = std::max(redraw_frames, 1);
    // A second after the last draw, one more (not counted) so the panel's
    // draw rate comes down to the truth: idle.
    const bool idle_refresh =
        redraw_frames <= 0 && !busy && status.ui_frames_per_second > 0.0f && now - last_draw >= 1.0;
    if (redraw_frames <= 0 && !idle_refresh) continue;
    if (busy && !paced) continue;

    if (!idle_refresh) draw_rate.drew(now);
    status.ui_frames_per_second = float(draw_rate.in_last_second(now));
    status.screenshot_pending = screenshot_pending;
    ImGui_ImplGlfw_NewFrame();
    const display::PanelActions actions = viewer.draw(session, width, height, status);
    if (!idle_refresh) ++draws;
    if (scripted_ready) ++ready_draws;
    last_draw = now;
    redraw_frames = std::max(redraw_frames - 1, 0);
    if (actions.reset_camera) session.reset_camera();
    if (actions.screenshot) screenshot_pending = true;
    if (!actions.open_scene.empty()) session.open_scene(actions.open_scene);

    if (window_shot_pending) {
      window_shot_pending = false;
      save_png(display::read_back_buffer(width, height), window_shot_path,
               status.screenshot_message);
    }
    if (scripted_done) {
      std::string message;
      if (!options.screenshot.empty())
        save_png(session.screenshot_image(viewer.settings.tone), options.screenshot, message);
      if (!options.window_shot.empty())
        save_png(display::read_back_buffer(width, height), options.window_shot, message);
      const tracer::FrameStats& stats = session.last_complete()->stats;
      const double seconds = now - start_time;
      std::printf(
          "tracelab view: %d frames of %dx%d, last %.1f ms render, %.2f Mrays/s; "
          "UI drew %ld times in %.2f s (%.1f per second)\n",
          frames_done, session.request().width, session.request().height, stats.render_ms,
          stats.mrays_per_second(), draws, seconds, seconds > 0 ? draws / seconds : 0.0);
      if (options.accumulate)
        std::printf("tracelab view: %d spp in %d passes; reference %d spp\n",
                    session.accumulated_spp(), session.passes(),
                    session.reference().samples_per_pixel());
      if (options.compare != CompareMode::off) {
        const FrameComparison& compared_with = viewer.comparison();
        if (compared_with.comparable())
          std::printf("tracelab view: compared with %s: RMSE %.6f, ramp top %.6f\n",
                      compared_with.b_label().c_str(), compared_with.error().rmse,
                      compared_with.shown_scale());
        else
          std::printf("tracelab view: not compared: %s\n", compared_with.reason().c_str());
      }
      if (!message.empty()) std::printf("%s\n", message.c_str());
      const bool failed = message.find("cannot") != std::string::npos;
      glfwSwapBuffers(window);
      return failed ? 1 : 0;
    }
    glfwSwapBuffers(window);
  }
  return 0;
}

}  // namespace tracelab
