#pragma once
// The ImGui panel: the stage (structure x scheduler, from the tracer's name
// tables), threads, tree settings, resolution, timings, scene facts, camera,
// display and screenshots. It edits the session's settings in place; the
// session sees the change on its next update and restarts the frame.
#include <string>
#include <vector>

#include "app/display/display_settings.h"
#include "app/display/screen_rect.h"
#include "app/viewer/viewer_session.h"

namespace tracelab::display {

// The choices the panel offers, read from the tracer's tables (the same the
// CLI's --stage, --accel, --scheduler and --build read).
struct PanelChoices {
  std::vector<std::string> stages;
  std::vector<std::string> structures;
  std::vector<std::string> schedulers;
  std::vector<std::string> build_modes;
};
PanelChoices panel_choices();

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
                               std::string& scene_field);

}  // namespace tracelab::display
