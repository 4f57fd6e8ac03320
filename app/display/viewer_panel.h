#pragma once
// The ImGui panel: the stage (accel x scheduler), threads, tree settings,
// resolution, timings, scene facts, camera, display and screenshots. Its
// combos and radio rows read the tracer's name tables and its sliders the
// settings' ranges, the same the CLI reads. It edits the session's settings in place; the
// session sees the change on its next update and restarts the frame.
#include <string>

#include "app/display/display_settings.h"
#include "app/display/screen_rect.h"
#include "app/display/see_why.h"
#include "app/viewer/viewer_session.h"

namespace tracelab::display {

// What the panel asked for this frame, beyond editing settings.
struct PanelActions {
  bool reset_camera = false;
  bool screenshot = false;
  std::string open_scene;  // a path typed into the panel
};

// Facts the panel shows that the session does not hold.
struct PanelStatus {
  float ui_frames_per_second = 0.0f;
  std::string screenshot_message;   // what was saved last, or why not
  bool screenshot_pending = false;  // waiting for the frame to complete
};

inline constexpr int kPanelWidth = 390;  // pixels, left column of the window

// ImGui's dark style, packed tighter so the whole panel fits 800 pixels.
void style_viewer_panel();

PanelActions draw_viewer_panel(ViewerSession& session, DisplaySettings& display,
                               const ScreenRect& rect, const PanelStatus& status,
                               std::string& scene_field, SeeWhy& see_why);

}  // namespace tracelab::display
