#pragma once
// `tracelab render`: one frame to a PNG, with its stats.
#include <CLI/CLI.hpp>
#include <string>

#include "app/cli/render_options.h"

namespace tracelab {

struct RenderCommand {
  RenderOptions options;
  std::string output = "tracelab.png";
  std::string stats_path;      // empty: no JSON
  bool reference = false;      // render this view's reference instead (cached EXR)
  bool measure_error = false;  // measure the frame against its view's reference
};

CLI::App* add_render_command(CLI::App& app, RenderCommand& command);
int run_render_command(const RenderCommand& command);

}  // namespace tracelab
