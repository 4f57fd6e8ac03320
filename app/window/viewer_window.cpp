#include "app/window/viewer_window.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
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

// Draws per second over the last second, measured by the loop itself (ImGui's
// own average assumes a steady stream of frames).
class DrawRate {
 public:
  void drew(double now) {
    times_.push_back(now);
    while (!times_.empty() && times_.front() < now - 1.0) times_.pop_front();
  }
  float per_second() const { return float(times_.size()); }

 private:
  std::deque<double> times_;
};

void save_png(const tracer::Image& image, const std::string& path, std::string& message) {
  try {
    tracer::write_png(image, path);
    message += (message.empty() ? "saved " : "\nsaved ") + path;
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
  CameraControls camera;
  DrawRate draw_rate;
  display::PanelStatus status;
  bool screenshot_pending = false;
  bool window_shot_pending = false;
  std::string window_shot_path;
  int redraw_frames = kSettleFrames;
  int frames_done = 0;
  double last_draw = -1.0;
  double last_time = glfwGetTime();
  const double start_time = last_time;
  long draws = 0;
  const bool scripted = options.frames > 0;

  while (!glfwWindowShouldClose(window)) {
    const bool busy = session.progress().busy || session.loading_scene() || scripted;
    if (redraw_frames > 0 || camera.dragging())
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
      save_png(session.screenshot_image(), session.screenshot_name(""), status.screenshot_message);
      window_shot_pending = true;
      window_shot_path = session.screenshot_name("-window");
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
    // With --accumulate the chart needs an error: the reference's first pass.
    const bool reference_ready = !options.accumulate ||
                                 session.reference().samples_per_pixel() > 0 ||
                                 !session.reference().error().empty();
    const bool scripted_done = scripted && frames_done >= options.frames && reference_ready;

    const bool changed = input.event_seen || update.rows || update.frame_finished ||
                         update.accuracy_changed || update.scene_changed || window_shot_pending ||
                         scripted_done;
    input.event_seen = false;
    if (changed) redraw_frames = std::max(redraw_frames, kSettleFrames);
    // While a frame renders, redraw at the busy pace for the progress bar.
    if (busy && now - last_draw >= kBusyFrameSeconds) redraw_frames = std::max(redraw_frames, 1);
    if (redraw_frames <= 0) continue;

    status.ui_frames_per_second = draw_rate.per_second();
    status.screenshot_pending = screenshot_pending;
    ImGui_ImplGlfw_NewFrame();
    const display::PanelActions actions = viewer.draw(session, width, height, status);
    draw_rate.drew(now);
    ++draws;
    last_draw = now;
    --redraw_frames;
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
        save_png(session.screenshot_image(), options.screenshot, message);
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
