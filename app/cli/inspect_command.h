#pragma once
// `tracelab inspect SCENE --pixel X,Y`: one pixel's ray tree (every ray the
// Whitted shader traced for it: primary, shadow, reflection, refraction),
// then each ray traced again, alone, through every structure: the boxes and
// triangles it tested there and what it found. What each optimisation buys,
// one ray at a time.
#include <CLI/CLI.hpp>
#include <string>

#include "app/cli/render_options.h"

namespace tracelab {

struct InspectCommand {
  RenderOptions options;
  std::string pixel;      // "X,Y", from the image's top-left corner
  std::string json_path;  // empty: no JSON
};

CLI::App* add_inspect_command(CLI::App& app, InspectCommand& command);
int run_inspect_command(const InspectCommand& command);

}  // namespace tracelab
