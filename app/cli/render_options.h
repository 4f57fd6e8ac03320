#pragma once
// The flags `render`, `bench` and `view` share, bound to one RenderSettings.
// Every name comes from its table (tracer/render/stage_table.h for stages,
// structures and schedulers; beside each enum for the rest) and every range
// from render_settings.h.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/tone_options.h"
#include "tracer/render/render_settings.h"

namespace tracelab {

struct RenderOptions {
  std::string scene;  // empty: the bundled default scene
  std::string stage;  // a preset; --accel/--scheduler override its halves
  std::string accel;  // --accel: overrides the stage's acceleration structure
  std::string scheduler;
  // By name, a row of build_modes(), packet_modes(), offset_methods() and
  // intersectors(); empty: keep the value in settings.
  std::string build;
  std::string packets;
  std::string offset;
  std::string intersector;
  std::vector<float> eye, target, up;
  std::optional<float> fov;
  std::vector<std::string> lights;  // "x,y,z[,intensity]"
  std::string view_file;            // --view-file: named views (app/io/view_file.h)
  std::string view;                 // --view: one of them, or a built-in, as the camera
  ToneOptions tone;                 // --exposure, --tonemap, --gamma: add_tone_options
  tracer::RenderSettings settings;
};

enum class OptionSet { render, bench };

void add_render_options(CLI::App& command, RenderOptions& options, OptionSet set);

// Folds the parsed strings into options.settings; throws tracer::InputError
// naming the flag when a value makes no sense.
tracer::RenderSettings resolve_settings(const RenderOptions& options);

}  // namespace tracelab
