#pragma once
// The viewer's GLFW window: GL 3.3 core context, ImGui's GLFW and OpenGL3
// backends, mouse and keyboard camera, drag and drop, screenshots, and a loop
// that draws only when something changed.
#include <optional>
#include <string>
#include <utility>

#include "app/viewer/frame_comparison.h"
#include "app/viewer/viewer_session.h"

namespace tracelab {

struct WindowOptions {
  int width = 1280;
  int height = 800;
  int frames = 0;  // > 0: exit after this many complete frames
  // Scripted: the frames are accumulated passes of one frame (and the run
  // also waits for the reference's first pass); otherwise pass 0, N times.
  bool accumulate = false;
  std::string screenshot;   // scripted: traced image path
  std::string window_shot;  // scripted: whole-window path
  // The A/B comparison against the view's reference from the start (the
  // scripted run also waits for the reference's first pass); showing_b: in
  // toggle mode, the reference on screen.
  CompareMode compare = CompareMode::off;
  bool compare_showing_b = false;
  // Scripted: inspect this pixel of the first complete frame (--inspect) and
  // wait for the inspection before saving.
  std::optional<std::pair<int, int>> inspect;
  // The BVH overlay on from the start, with this depth range (--overlay-depth).
  std::optional<std::pair<int, int>> overlay_depth;
  // The display's tone mapping from the start (--exposure, --tonemap, --gamma).
  tracer::ToneMapping tone;
};

// Why a window could not open ("" when it can): no display, no GL 3.3.
std::string display_unavailable_reason();

// Runs the window until it closes (or the scripted frames are done). Returns
// the process exit code. Throws display::DisplayError when GL cannot start.
int run_viewer_window(ViewerSession& session, const WindowOptions& options);

}  // namespace tracelab
