#include "app/cli/view_command.h"

#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/depth_range_option.h"
#include "app/cli/pixel_option.h"
#include "app/cli/render_command.h"
#include "app/display/display_error.h"
#include "app/io/scene_files.h"
#include "app/viewer/viewer_session.h"
#include "app/window/viewer_window.h"
#include "tracer/base/error.h"
#include "tracer/render/renderer.h"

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

// --compare's names: how the scripted run shows the frame against its view's reference.
struct CompareChoice {
  const char* name;
  CompareMode mode;
  bool showing_b;
  const char* summary;
};
constexpr CompareChoice kCompareChoices[] = {
    {"reference", CompareMode::toggle, true, "the reference instead of the frame"},
    {"split", CompareMode::split, false, "the frame left, the reference right"},
    {"diff", CompareMode::difference, false, "max |frame - reference| per pixel, false colour"},
};

std::string compare_help() {
  std::string help =
      "With --frames: show the frame against its view's reference (waits for the reference's "
      "first pass):";
  for (const CompareChoice& c : kCompareChoices)
    help += std::string(" ") + c.name + " (" + c.summary + ")";
  return help;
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
  add_tone_options(*sub, command.options.tone);
  // The shared options give render's fixed size as the default; here the
  // image follows the window unless a size is given.
  const tracer::RenderSettings defaults;
  const std::string fixed = "; --width or --height fixes the size, the edge not given at " +
                            std::to_string(defaults.width) + "x" + std::to_string(defaults.height) +
                            "'s";
  sub->get_option("--width")
      ->description("Image width in pixels (default: the image follows the window" + fixed + ")")
      ->default_str("");
  sub->get_option("--height")
      ->description("Image height in pixels (default: the image follows the window" + fixed + ")")
      ->default_str("");
  sub->add_option("--frames", command.frames, "Render this many complete frames, save, and exit")
      ->check(CLI::Range(1, 100000));
  sub->add_flag("--accumulate", command.accumulate,
                "With --frames: accumulate N passes of one frame (alternating with the "
                "reference's passes while it is behind) instead of rendering pass 0 N times");
  sub->add_option("--screenshot", command.screenshot,
                  "With --frames: save the traced image here (full resolution PNG)");
  sub->add_option("--window-shot", command.window_shot,
                  "With --frames: save the whole window, panel included, here");
  std::vector<std::string> compare_names;
  for (const CompareChoice& c : kCompareChoices) compare_names.emplace_back(c.name);
  sub->add_option("--compare", command.compare, compare_help())
      ->check(CLI::IsMember(compare_names));
  sub->add_option("--inspect", command.inspect,
                  "With --frames: inspect pixel X,Y (column, row from the top-left corner) of "
                  "the first complete frame, as a left click does, and wait for it before saving");
  sub->add_option("--overlay-depth", command.overlay_depth,
                  "Draw the BVH's boxes of depths A..B (the root is 0) over the image (octree, "
                  "sah, wide)");
  sub->add_option("--nice", command.render_nice,
                  "Nice increment of the render threads, the frames' and the reference's (0: "
                  "equal to the UI thread)")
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
  if (command.frames == 0 && !command.compare.empty())
    throw tracer::InputError(
        "--compare needs --frames N (in the window, pick a mode at the bottom "
        "of the panel)");
  if (command.frames == 0 && !command.inspect.empty())
    throw tracer::InputError("--inspect needs --frames N (in the window, left-click the image)");
  WindowOptions window;
  parse_window_size(command.window_size, window);
  for (const CompareChoice& c : kCompareChoices)
    if (command.compare == c.name) {
      window.compare = c.mode;
      window.compare_showing_b = c.showing_b;
    }
  if (!command.inspect.empty()) {
    window.inspect = parse_pixel(command.inspect, "--inspect");
    // The size may follow the window, but no image has a pixel left of or above its corner.
    if (window.inspect->first < 0 || window.inspect->second < 0)
      throw tracer::InputError("--inspect " + command.inspect +
                               " is outside any image (x and y count from 0 at the top-left "
                               "corner)");
  }
  if (!command.overlay_depth.empty())
    window.overlay_depth = parse_depth_range(command.overlay_depth, "--overlay-depth");
  window.frames = command.frames;
  window.accumulate = command.accumulate;
  window.screenshot = command.screenshot;
  window.window_shot = command.window_shot;
  window.tone = resolve_tone(command.options.tone);
  const tracer::RenderSettings settings = resolve_settings(command.options);
  // A fixed size is known now: a pixel outside it fails before any window.
  if (window.inspect && command.fixed_resolution)
    tracer::validate_pixel(settings, window.inspect->first, window.inspect->second, "--inspect");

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
