#include "app/cli/view_command.h"

#include <cstdio>

#include "app/cli/render_command.h"
#include "app/display/display_error.h"
#include "app/io/scene_files.h"
#include "app/viewer/viewer_session.h"
#include "app/window/viewer_window.h"
#include "tracer/base/error.h"

namespace tracelab {
namespace {

void parse_window_size(const std::string& text, WindowOptions& window) {
  int width = 0, height = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &extra) != 2 || width < 64 ||
      height < 64 || width > 16384 || height > 16384)
    throw tracer::InputError("--window '" + text + "': expected WIDTHxHEIGHT, 64 to 16384 each");
  window.width = width;
  window.height = height;
}

// No window: the same frame `tracelab render` makes, to the fallback PNG.
int render_instead(const ViewCommand& command, const std::string& reason) {
  const std::string output =
      !command.screenshot.empty() ? command.screenshot : command.fallback_output;
  std::fprintf(stderr, "tracelab view: no display (%s): rendering %s to %s instead\n",
               reason.c_str(),
               command.options.scene.empty() ? "the default scene" : command.options.scene.c_str(),
               output.c_str());
  RenderCommand render;
  render.options = command.options;
  render.output = output;
  return run_render_command(render);
}

}  // namespace

CLI::App* add_view_command(CLI::App& app, ViewCommand& command) {
  CLI::App* sub = app.add_subcommand(
      "view",
      "Open the interactive viewer (the default command; renders a PNG when there is no display)");
  add_render_options(*sub, command.options, OptionSet::render);
  sub->add_option("--frames", command.frames, "Render this many complete frames, save, and exit")
      ->check(CLI::Range(1, 100000));
  sub->add_flag("--accumulate", command.accumulate,
                "With --frames: accumulate N passes of one frame (and wait for the reference's "
                "first pass) instead of rendering pass 0 N times");
  sub->add_option("--screenshot", command.screenshot,
                  "With --frames: save the traced image here (full resolution PNG)");
  sub->add_option("--window-shot", command.window_shot,
                  "With --frames: save the whole window, panel included, here");
  sub->add_option("--nice", command.render_nice,
                  "Nice increment of the render threads (0: equal to the UI thread)")
      ->check(CLI::Range(0, 19))
      ->capture_default_str();
  sub->add_option("--window", command.window_size, "Window size WIDTHxHEIGHT")
      ->capture_default_str();
  sub->add_option("-o,--output", command.fallback_output,
                  "Where to render the PNG when there is no display")
      ->capture_default_str();
  command.command = sub;
  return sub;
}

int run_view_command(ViewCommand& command) {
  if (command.command)
    command.fixed_resolution =
        command.command->count("--width") > 0 || command.command->count("--height") > 0;
  if (command.frames == 0 && (!command.screenshot.empty() || !command.window_shot.empty()))
    throw tracer::InputError(
        "--screenshot and --window-shot need --frames N (in the window, press F12)");
  WindowOptions window;
  parse_window_size(command.window_size, window);
  window.frames = command.frames;
  window.accumulate = command.accumulate;
  window.screenshot = command.screenshot;
  window.window_shot = command.window_shot;
  const tracer::RenderSettings settings = resolve_settings(command.options);

  const std::string reason = display_unavailable_reason();
  if (!reason.empty()) return render_instead(command, reason);

  const std::string path =
      command.options.scene.empty() ? default_scene_path() : command.options.scene;
  ViewerSession session(settings, command.fixed_resolution, command.render_nice);
  session.bookmarks.open(command.options.view_file);
  if (command.frames > 0) {
    // A scripted run renders exactly the passes it was asked for.
    session.accumulate = command.accumulate;
    session.max_accumulated_spp = command.frames * settings.spp;
  }
  session.set_scene(load_scene(path), path);
  try {
    return run_viewer_window(session, window);
  } catch (const display::DisplayError& e) {
    return render_instead(command, e.what());
  }
}

}  // namespace tracelab
