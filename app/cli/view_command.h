#pragma once
// `tracelab view [SCENE]` (and `tracelab` with no arguments): the interactive
// viewer. With --frames N it renders N complete frames, saves the screenshots
// asked for and exits (how tests and scripts drive it). With no display it
// says so and renders a PNG instead.
#include <CLI/CLI.hpp>
#include <string>

#include "app/cli/render_options.h"

namespace tracelab {

struct ViewCommand {
  RenderOptions options;
  int frames = 0;             // 0: interactive until the window closes
  bool accumulate = false;    // with --frames: N accumulated passes, not N renders of pass 0
  std::string screenshot;     // the traced image after the last frame (needs --frames)
  std::string window_shot;    // the whole window, panel included (needs --frames)
  std::string compare;        // with --frames: reference, split or diff against the reference
  std::string inspect;        // "X,Y": inspect that pixel (needs --frames)
  std::string overlay_depth;  // "A..B": the BVH overlay on, those depths
  std::string window_size = "1280x800";
  std::string fallback_output = "tracelab.png";  // written when there is no display
  int render_nice = 5;                           // the tracer's threads yield to the UI thread
  bool fixed_resolution = false;  // --width or --height given: do not follow the window
  CLI::App* command = nullptr;
};

CLI::App* add_view_command(CLI::App& app, ViewCommand& command);
int run_view_command(ViewCommand& command);

}  // namespace tracelab
