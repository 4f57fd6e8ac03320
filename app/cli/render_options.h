#pragma once
// The flags `render`, `bench` and (later) `view` share, bound to one
// RenderSettings. Stage and structure names come from tracer/stage_table.h.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tracer/render/render_settings.h"

namespace tracelab {

struct RenderOptions {
  std::string scene;  // empty: the bundled default scene
  std::string stage;  // a preset; --accel/--scheduler override its halves
  std::string accel;  // --accel: overrides the stage's acceleration structure
  std::string scheduler;
  std::string build = "sequential";
  std::string packets = "on";
  std::string offset = "epsilon";
  std::string intersector = "mt";
  std::vector<float> eye, target, up;
  std::optional<float> fov;
  std::vector<std::string> lights;  // "x,y,z[,intensity]"
  tracer::RenderSettings settings;
};

enum class OptionSet { render, bench };

void add_render_options(CLI::App& command, RenderOptions& options, OptionSet set);

// Folds the parsed strings into options.settings; throws tracer::InputError
// naming the flag when a value makes no sense.
tracer::RenderSettings resolve_settings(const RenderOptions& options);

}  // namespace tracelab
