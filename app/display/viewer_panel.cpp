#include "app/display/viewer_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

#include "app/display/choice_radios.h"
#include "app/display/elided_text.h"
#include "app/display/inspector_panel.h"
#include "app/display/lights_panel.h"
#include "app/display/results_panel.h"
#include "app/display/tone_panel.h"
#include "app/display/views_panel.h"
#include "app/viewer/plot_scale.h"
#include "tracer/accel/octree_bvh.h"
#include "tracer/base/name_table.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/stage_table.h"

namespace tracelab::display {
namespace {

// The sliders' ranges and defaults are the settings' own (render_settings.h).
using Settings = tracer::RenderSettings;
constexpr int kDefaultLeafSize = Settings{}.leaf_size;
const ImVec4 kErrorColour{1.0f, 0.45f, 0.4f, 1.0f};
const ImVec4 kWarningColour{1.0f, 0.8f, 0.35f, 1.0f};
const ImVec4 kDimColour{0.65f, 0.65f, 0.7f, 1.0f};
// The chart's colours: every point, the configuration on screen, the front.
const ImU32 kPointColour = IM_COL32(110, 170, 255, 255);
const ImU32 kCurrentPointColour = IM_COL32(255, 150, 30, 255);
const ImU32 kFrontColour = IM_COL32(120, 220, 120, 200);
const ImU32 kGridColour = IM_COL32(255, 255, 255, 40);
constexpr float kChartHeight = 170.0f;  // pixels
constexpr int kMaxPanelAccumulatedSpp = 4096;
constexpr int kScreenshotLines = 2;  // the image's and the window's "saved" lines
// Below this share of the cores' time the render threads did not have them:
// another process took some, and the frame's wall time says so too.
constexpr double kBusyCpuUtilisation = 0.75;
// Shorter frames are mostly the threads' start and end, not a share of the cores.
constexpr double kBusyMinimumRenderMs = 100.0;

// A combo over a table's names, each row's summary as its tooltip; returns
// true when the user picked another one.
template <class Row>
bool name_combo(const char* label, std::string& value, std::span<const Row> rows,
                const char* shown) {
  bool changed = false;
  // HeightLargest: the default (8 items) hid the stage table's ninth.
  if (ImGui::BeginCombo(label, shown, ImGuiComboFlags_HeightLargest)) {
    for (const Row& row : rows) {
      const bool selected = value == row.name;
      if (ImGui::Selectable(row.name, selected)) {
        changed = value != row.name;
        value = row.name;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", row.summary);
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  return changed;
}

void stage_section(ViewerSession& session) {
  tracer::RenderSettings& s = session.settings;
  const tracer::StagePreset* preset = tracer::stage_of(s);
  std::string stage = preset ? preset->name : "";
  const std::string shown = preset ? stage : "custom pair";
  if (name_combo("stage", stage, tracer::stage_presets(), shown.c_str())) {
    const tracer::StagePreset* picked = tracer::find_stage(stage);
    s.accel = picked->accel;
    s.scheduler = picked->scheduler;
  }
  // Always one line, so the combos below stay where the mouse expects them.
  char report[96];
  if (preset && preset->report_ms > 0)
    std::snprintf(report, sizeof report, "report: %.0f ms (1024x768, CornellBox-Water)",
                  preset->report_ms);
  else
    std::snprintf(report, sizeof report, "report: no figure for this %s",
                  preset ? "stage" : "pair");
  ImGui::TextColored(kDimColour, "%s", report);
  name_combo("accel", s.accel, tracer::accel_kinds(), s.accel.c_str());
  name_combo("scheduler", s.scheduler, tracer::scheduler_kinds(), s.scheduler.c_str());

  const tracer::SchedulerKind* scheduler = tracer::find_scheduler(s.scheduler);
  const bool pooled = scheduler && scheduler->uses_threads;
  ImGui::BeginDisabled(!pooled);
  char thread_format[48] = "%d";
  if (s.threads == Settings::kAllCores)
    std::snprintf(thread_format, sizeof thread_format, "all cores (%d)",
                  tracer::hardware_threads());
  ImGui::SliderInt("threads", &s.threads, Settings::kThreadsSliderRange.min,
                   Settings::kThreadsSliderRange.max, thread_format, ImGuiSliderFlags_AlwaysClamp);
  ImGui::EndDisabled();
  elided_text(scheduler ? scheduler->summary : "", kDimColour);  // one line, pooled or not

  const tracer::AccelKind* structure = tracer::find_accel(s.accel);
  const bool tree = structure && structure->uses_tree_settings;
  ImGui::BeginDisabled(!tree);
  // "auto" is a checkbox of its own: on the slider it sat at -1 beside 0
  // (one leaf), and typing 0 gave depth 0, not auto.
  bool automatic = s.bvh_depth == Settings::kAutoBvhDepth;
  const auto& last = session.last_complete();
  const int auto_depth =
      last && last->settings.bvh_depth < 0 && last->stats.accel.depth_limit > 0
          ? last->stats.accel.depth_limit
      : session.scene() ? tracer::auto_octree_depth(session.scene()->triangle_count(), s.leaf_size)
                        : 0;
  const float slider_right = ImGui::GetCursorPosX() + ImGui::CalcItemWidth();
  if (ImGui::Checkbox("auto##bvh_depth", &automatic))
    s.bvh_depth = automatic ? Settings::kAutoBvhDepth : auto_depth;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("depth chosen from the scene's size");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(std::max(slider_right - ImGui::GetCursorPosX(), 40.0f));
  char depth_format[48] = "%d";
  if (!tree)
    std::snprintf(depth_format, sizeof depth_format, "n/a for this structure");
  else if (automatic)
    std::snprintf(depth_format, sizeof depth_format, "auto: %d", auto_depth);
  // No tree: the grab rests at the left, off the "n/a" text.
  int depth = !tree ? Settings::kBvhDepthRange.min : automatic ? auto_depth : s.bvh_depth;
  ImGui::BeginDisabled(automatic);
  if (ImGui::SliderInt("BVH depth", &depth, Settings::kBvhDepthRange.min,
                       Settings::kBvhDepthRange.max, depth_format, ImGuiSliderFlags_AlwaysClamp) &&
      !automatic)
    s.bvh_depth = depth;
  ImGui::EndDisabled();
  char leaf_format[48] = "%d";
  if (!tree)
    std::snprintf(leaf_format, sizeof leaf_format, "n/a for this structure");
  else if (s.leaf_size == kDefaultLeafSize)
    std::snprintf(leaf_format, sizeof leaf_format, "%d (default)", kDefaultLeafSize);
  int no_leaf = Settings::kLeafSizeSliderRange.min;
  ImGui::SliderInt("leaf size", tree ? &s.leaf_size : &no_leaf, Settings::kLeafSizeSliderRange.min,
                   Settings::kLeafSizeSliderRange.max, leaf_format, ImGuiSliderFlags_AlwaysClamp);
  choice_radios("build", s.build, tracer::build_modes());
  ImGui::EndDisabled();
  choice_radios("packets", s.packets, tracer::packet_modes());
  ImGui::SliderInt("bounces", &s.bounces, Settings::kBouncesSliderRange.min,
                   Settings::kBouncesSliderRange.max, "%d", ImGuiSliderFlags_AlwaysClamp);
}

// The knobs that trade accuracy for speed (see README, "Speed against accuracy").
void accuracy_section(ViewerSession& session) {
  tracer::RenderSettings& s = session.settings;
  ImGui::SliderInt("samples/pixel", &s.spp, Settings::kSppSliderRange.min,
                   Settings::kSppSliderRange.max, "%d",
                   ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
  char light_format[48] = "%d";
  if (s.light_samples == 0) std::snprintf(light_format, sizeof light_format, "point lights");
  ImGui::SliderInt("light samples", &s.light_samples, Settings::kLightSamplesSliderRange.min,
                   Settings::kLightSamplesSliderRange.max, light_format,
                   ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("> 0: the emissive triangles are area lights (soft shadows)");
  choice_radios("offset", s.offset, tracer::offset_methods());
  choice_radios("triangle test", s.intersector, tracer::intersectors());
}

void resolution_section(ViewerSession& session) {
  ImGui::Checkbox("follow window", &session.follow_window);
  if (!session.follow_window) {
    int size[2] = {session.settings.width, session.settings.height};
    if (ImGui::InputInt2("size", size, ImGuiInputTextFlags_EnterReturnsTrue)) {
      constexpr tracer::SettingRange edge = Settings::kImageEdgeRange;
      session.settings.width = std::clamp(size[0], edge.min, edge.max);
      session.settings.height = std::clamp(size[1], edge.min, edge.max);
    }
  }
  ImGui::SliderFloat("resolution", &session.resolution_scale, 0.1f, 1.0f, "%.2fx",
                     ImGuiSliderFlags_AlwaysClamp);
  ImGui::Checkbox("lower resolution while moving", &session.preview_while_moving);
  const tracer::RenderSettings& r = session.request();
  ImGui::TextColored(kDimColour, "rendering %dx%d%s", r.width, r.height,
                     session.previewing() ? " (preview)" : "");
}

void frame_section(ViewerSession& session) {
  const tracer::BackgroundRenderer::Progress p = session.progress();
  char overlay[96];
  if (p.busy && p.pixels_total > 0) {
    const int rows = int(p.pixels_done / std::max(session.request().width, 1));
    if (session.requested_pass() > 0)
      std::snprintf(overlay, sizeof overlay, "pass %d: rows %d / %d, %.1f s",
                    session.requested_pass() + 1, rows, session.request().height,
                    p.elapsed_ms / 1e3);
    else
      std::snprintf(overlay, sizeof overlay, "rows %d / %d, %.1f s", rows, session.request().height,
                    p.elapsed_ms / 1e3);
    ImGui::ProgressBar(float(double(p.pixels_done) / double(p.pixels_total)), ImVec2(-FLT_MIN, 0),
                       overlay);
  } else {
    ImGui::ProgressBar(session.current_frame_complete() ? 1.0f : 0.0f, ImVec2(-FLT_MIN, 0),
                       session.current_frame_complete() ? "complete" : "waiting");
  }
  if (!session.render_error().empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "%s", session.render_error().c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::Text("samples per pixel: %d (%d %s)%s", session.accumulated_spp(), session.passes(),
              session.passes() == 1 ? "pass" : "passes",
              session.accumulating() ? ", rendering more"
              : session.accumulate && session.current_frame_complete() &&
                      session.accumulation_waits_for_reference()
                  ? ", waiting for reference"
                  : "");
  ImGui::Checkbox("accumulate", &session.accumulate);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("while the camera and settings stay still, more passes refine the image");
  ImGui::SameLine();
  ImGui::SliderInt("up to spp", &session.max_accumulated_spp, 1, kMaxPanelAccumulatedSpp, "%d",
                   ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
  // The same rows from the first frame on, so the panel below never jumps.
  const auto& history = session.history();
  const FrameTimes last = history.empty() ? FrameTimes{} : history.back();
  const auto& complete = session.last_complete();
  const tracer::FrameStats& f = session.accumulated_stats();
  const bool known = complete.has_value();
  // Until the new configuration's frame completes, the numbers are the
  // previous one's: greyed, and the line above says so.
  const bool stale = known && !session.current_frame_complete();
  const int passes = session.accumulated_stats_passes();
  if (!known)
    ImGui::TextColored(kDimColour, "after the first frame");
  else if (stale)
    ImGui::TextColored(kWarningColour, "previous configuration's, until this one completes");
  else
    ImGui::TextColored(kDimColour, "totals of %d %s on screen; frame, upload: the last", passes,
                       passes == 1 ? "pass" : "passes");
  const tracer::AccelKind* structure =
      known ? tracer::find_accel(complete->settings.accel) : nullptr;
  const bool counted = structure && structure->counts_traversal;  // embree does not count
  const ImVec4 value_colour = stale ? kDimColour : ImGui::GetStyleColorVec4(ImGuiCol_Text);
  // Two facts per row: name, value, name, value.
  if (ImGui::BeginTable("timings", 4)) {
    // Fixed name columns, equal value columns: widths must not follow the
    // first frame's "-" placeholders.
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, 70.0f);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("name2", ImGuiTableColumnFlags_WidthFixed, 70.0f);
    ImGui::TableSetupColumn("value2", ImGuiTableColumnFlags_WidthStretch);
    const auto cell = [&](const char* name, const char* text) {
      ImGui::TableNextColumn();
      ImGui::TextColored(kDimColour, "%s", name);
      ImGui::TableNextColumn();
      ImGui::TextColored(known ? value_colour : kDimColour, "%s", known ? text : "-");
    };
    const auto row = [&](const char* name, const char* format, auto value) {
      char text[64];
      std::snprintf(text, sizeof text, format, value);
      cell(name, text);
    };
    const auto count = [&](const char* name, uint64_t value, bool valid = true) {
      if (valid)
        row(name, "%llu", (unsigned long long)value);
      else
        cell(name, "n/a");
    };
    // Render, CPU, rays and Mrays/s: one set of passes, so Mrays/s = rays / render.
    row("render", "%.1f ms", f.render_ms);
    row("Mrays/s", "%.2f", f.mrays_per_second());
    row("CPU", "%.1f ms", f.cpu_ms);
    row("CPU use", "%.0f%%", 100.0 * f.cpu_utilisation());
    count("rays", f.rays.total());
    count("primary", f.rays.primary);
    count("shadow", f.rays.shadow);
    count("secondary", f.rays.secondary);
    count("boxes", f.traversal.boxes_tested, counted);
    count("triangles", f.traversal.triangles_tested, counted);
    row("frame", "%.1f ms", last.frame_ms);
    row("upload", "%.2f ms", last.upload_ms);
    row("threads", "%d", f.threads);
    row("passes", "%d", passes);
    ImGui::EndTable();
  }
  // A reused tree took no time this frame, but it was built once.
  char build[64] = "-";
  if (known && f.tree_cached)
    std::snprintf(build, sizeof build, "cached (built in %.1f ms)", f.tree_build_ms);
  else if (known)
    std::snprintf(build, sizeof build, "%.2f ms", f.build_ms);
  ImGui::TextColored(kDimColour, "BVH build");
  ImGui::SameLine(76.0f);
  ImGui::TextColored(known ? value_colour : kDimColour, "%s", build);
  // Always one line, empty when the cores were the tracer's: the panel must not jump.
  if (known && !stale && f.render_ms >= kBusyMinimumRenderMs &&
      f.cpu_utilisation() < kBusyCpuUtilisation)
    ImGui::TextColored(kWarningColour, "machine busy: the render threads got %.0f%% of the cores",
                       100.0 * f.cpu_utilisation());
  else
    ImGui::NewLine();
  float times[ViewerSession::kHistoryFrames];
  const int frames = int(std::min(history.size(), ViewerSession::kHistoryFrames));
  for (int i = 0; i < frames; ++i)
    times[i] = float(history[history.size() - size_t(frames) + size_t(i)].render_ms);
  const PlotScale scale = robust_plot_scale(std::span<const float>(times, size_t(frames)));
  char plot_label[96];
  if (scale.robust)
    std::snprintf(plot_label, sizeof plot_label, "render ms, %d frames: top %.1f (p95), %d above",
                  frames, scale.top, scale.clipped);
  else
    std::snprintf(plot_label, sizeof plot_label, "render ms, last %d frames (max %.1f)", frames,
                  scale.slowest);
  // ImGui 1.86's PlotLines takes its size literally (no -FLT_MIN = "to the edge").
  ImGui::PlotLines("##frame_times", times, frames, 0, plot_label, 0.0f, scale.top,
                   ImVec2(ImGui::GetContentRegionAvail().x, 48.0f));
  if (scale.clipped > 0 && frames > 1) {
    // A red tick on the top edge over each frame the scale clips.
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const ImVec2 pad = ImGui::GetStyle().FramePadding;
    const float x0 = lo.x + pad.x, x1 = hi.x - pad.x;
    ImDrawList* draw = ImGui::GetWindowDrawList();
    for (int i = 0; i < frames; ++i)
      if (times[i] > scale.top) {
        const float x = x0 + (x1 - x0) * float(i) / float(frames - 1);
        draw->AddLine(ImVec2(x, lo.y + pad.y), ImVec2(x, lo.y + pad.y + 6.0f),
                      ImGui::GetColorU32(kErrorColour), 2.0f);
      }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("red: %d frames above the scale (slowest %.1f ms)", scale.clipped,
                        scale.slowest);
  }
}

void scene_section(ViewerSession& session, PanelActions& actions, std::string& scene_field) {
  const tracer::Scene* scene = session.scene();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(session.scene_path().c_str());
  ImGui::PopTextWrapPos();
  if (scene) {
    const double n = double(std::max<size_t>(scene->triangle_count(), 1));
    ImGui::Text("%zu triangles, %zu shapes, %zu materials, %.0f B/tri", scene->triangle_count(),
                scene->shapes.size(), scene->materials.size(), double(scene->memory_bytes()) / n);
    const auto& frame = session.last_complete();
    if (!frame) {
      ImGui::TextColored(kDimColour, "BVH: after the first frame");
      ImGui::NewLine();
    } else {
      const tracer::AccelStats& a = frame->stats.accel;
      if (a.nodes > 0) {
        ImGui::Text("BVH %zu nodes, %zu leaves, depth %d (limit %d)", a.nodes, a.leaves, a.depth,
                    a.depth_limit);
        ImGui::Text("BVH %.1f bytes/triangle, <= %zu triangles/leaf", double(a.bytes) / n,
                    a.max_leaf_triangles);
      } else {
        ImGui::TextColored(kDimColour, "no tree: every ray tests every triangle");
        ImGui::NewLine();
      }
    }
  }
  ImGui::SetNextItemWidth(-70.0f);
  const bool entered = ImGui::InputTextWithHint("##scene_path", "scene.obj, or drop one here",
                                                &scene_field, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  ImGui::BeginDisabled(session.loading_scene());
  if ((ImGui::Button("open") || entered) && !scene_field.empty()) actions.open_scene = scene_field;
  ImGui::EndDisabled();
  const std::string& message = session.scene_message();
  if (!message.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    const bool error = message.rfind("not loaded", 0) == 0;
    ImGui::TextColored(error                     ? kErrorColour
                       : session.loading_scene() ? kDimColour
                                                 : kWarningColour,
                       "%s", message.c_str());
    ImGui::PopTextWrapPos();
  }
}

void camera_section(ViewerSession& session, PanelActions& actions) {
  const tracer::CameraSettings c = session.shown_camera();
  ImGui::Text("eye    %.3f, %.3f, %.3f", c.eye.x, c.eye.y, c.eye.z);
  ImGui::Text("target %.3f, %.3f, %.3f", c.target.x, c.target.y, c.target.z);
  ImGui::Text("fov    %.1f degrees", c.vertical_fov_degrees);
  if (ImGui::Button("reset camera")) actions.reset_camera = true;
  ImGui::TextColored(kDimColour, "right: orbit, middle: pan, wheel: zoom, WASDQE: fly");
  ImGui::TextColored(kDimColour, "Shift: fly faster");
}

void display_section(DisplaySettings& display, const ViewerSession& session) {
  tone_controls(display.tone);
  ImGui::Checkbox("heat map: tests per pixel", &display.heat_map);
  ImGui::BeginDisabled(!display.heat_map);
  int channel = display.heat_channel == CostChannel::boxes ? 0 : 1;
  ImGui::RadioButton("boxes", &channel, 0);
  ImGui::SameLine();
  ImGui::RadioButton("triangles", &channel, 1);
  display.heat_channel = channel == 0 ? CostChannel::boxes : CostChannel::triangles;
  ImGui::EndDisabled();
  if (display.heat_map) {
    const auto& costs = session.shown_costs();
    const auto& values = display.heat_channel == CostChannel::boxes ? costs.boxes : costs.triangles;
    const uint32_t most = values.empty() ? 0 : *std::max_element(values.begin(), values.end());
    const tracer::AccelKind* structure = tracer::find_accel(session.request().accel);
    if (structure && !structure->counts_traversal)
      ImGui::TextColored(kDimColour, "n/a: %s does not count its tests", structure->name);
    else
      ImGui::TextColored(kDimColour, "black 0 ... white %u (log scale)", most);
  }
}

// Log-log axes over [lo, hi] decades, whole decades at least one apart.
struct LogRange {
  float lo = 0.0f, hi = 1.0f;
  void include(double value) {
    const float v = float(std::log10(std::max(value, 1e-9)));
    if (empty) {
      lo = hi = v;
      empty = false;
    } else {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  void round_out() {
    lo = std::floor(lo);
    hi = std::max(std::ceil(hi), lo + 1.0f);
  }
  // 0 at lo, 1 at hi.
  float at(double value) const {
    return (float(std::log10(std::max(value, 1e-9))) - lo) / (hi - lo);
  }
  bool empty = true;
};

void reference_status(const ViewReference& reference) {
  if (!reference.error().empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "reference: %s", reference.error().c_str());
    ImGui::PopTextWrapPos();
  } else if (!reference.has_view()) {
    ImGui::TextColored(kDimColour, "reference: when the camera rests");
  } else if (reference.cached()) {
    ImGui::TextColored(kDimColour, "reference: %s, %d spp, read from the cache",
                       reference.light_model(), reference.samples_per_pixel());
  } else if (reference.complete()) {
    ImGui::TextColored(kDimColour, "reference: %s, %d spp, complete", reference.light_model(),
                       reference.samples_per_pixel());
  } else {
    ImGui::TextColored(kDimColour, "reference: %s, %d / %d spp%s", reference.light_model(),
                       reference.samples_per_pixel(), reference.target_samples_per_pixel(),
                       reference.rendering() ? ", rendering" : ", paused");
  }
}

// Each finished frame as a point (render ms, RMSE against the reference),
// log-log; the configuration on screen in orange, the Pareto front in green.
void speed_accuracy_section(const ViewerSession& session) {
  reference_status(session.reference());
  const AccuracyPoints& accuracy = session.accuracy_points();
  const std::vector<AccuracyPoint>& points = accuracy.points();
  LogRange x, y;
  int waiting = 0;
  for (const AccuracyPoint& p : points) {
    if (!p.error) {
      ++waiting;
      continue;
    }
    x.include(p.render_ms);
    y.include(p.error->rmse);
  }
  x.round_out();
  y.round_out();

  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size(ImGui::GetContentRegionAvail().x, kChartHeight);
  ImGui::InvisibleButton("##speed_accuracy", size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float left = origin.x + 40.0f, right = origin.x + size.x - 6.0f;
  const float top = origin.y + 4.0f, bottom = origin.y + size.y - 16.0f;
  const auto screen = [&](const AccuracyPoint& p) {
    return ImVec2(left + x.at(p.render_ms) * (right - left),
                  bottom - y.at(p.error->rmse) * (bottom - top));
  };
  draw->AddRect(ImVec2(left, top), ImVec2(right, bottom), kGridColour);
  const ImU32 text = ImGui::GetColorU32(kDimColour);
  char label[32];
  for (float d = x.lo; d <= x.hi + 0.5f; d += 1.0f) {
    const float sx = left + (d - x.lo) / (x.hi - x.lo) * (right - left);
    draw->AddLine(ImVec2(sx, top), ImVec2(sx, bottom), kGridColour);
    const double ms = std::pow(10.0, double(d));
    if (ms < 1000.0)
      std::snprintf(label, sizeof label, "%g ms", ms);
    else
      std::snprintf(label, sizeof label, "%g s", ms / 1000.0);
    const float width = ImGui::CalcTextSize(label).x;
    draw->AddText(ImVec2(std::clamp(sx - width / 2.0f, left, right - width), bottom + 2.0f), text,
                  label);
  }
  for (float d = y.lo; d <= y.hi + 0.5f; d += 1.0f) {
    const float sy = bottom - (d - y.lo) / (y.hi - y.lo) * (bottom - top);
    draw->AddLine(ImVec2(left, sy), ImVec2(right, sy), kGridColour);
    std::snprintf(label, sizeof label, "1e%d", int(d));
    draw->AddText(ImVec2(origin.x, std::clamp(sy - 7.0f, top, bottom - 14.0f)), text, label);
  }
  draw->AddText(ImVec2(left + 4.0f, top + 2.0f), text, "RMSE");
  const char* x_title = "render time";
  draw->AddText(ImVec2(right - ImGui::CalcTextSize(x_title).x - 4.0f, bottom - 16.0f), text,
                x_title);
  const char* legend = "Pareto front";
  draw->AddText(ImVec2(right - ImGui::CalcTextSize(legend).x - 4.0f, top + 2.0f), kFrontColour,
                legend);
  const std::vector<size_t> front = accuracy.pareto_front();
  for (size_t i = 1; i < front.size(); ++i)
    draw->AddLine(screen(points[front[i - 1]]), screen(points[front[i]]), kFrontColour, 1.5f);
  const AccuracyPoint* nearest = nullptr;
  float nearest_distance = 8.0f * 8.0f;  // hover radius, squared pixels
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  // The current configuration's points last, on top.
  for (int current = 0; current < 2; ++current)
    for (const AccuracyPoint& p : points) {
      if (!p.error || (p.configuration == session.configuration()) != (current == 1)) continue;
      const ImVec2 c = screen(p);
      draw->AddCircleFilled(c, current ? 4.5f : 3.0f, current ? kCurrentPointColour : kPointColour);
      const float dx = c.x - mouse.x, dy = c.y - mouse.y;
      if (hovered && dx * dx + dy * dy < nearest_distance) {
        nearest_distance = dx * dx + dy * dy;
        nearest = &p;
      }
    }
  if (nearest)
    ImGui::SetTooltip("%s\n%d spp (%d %s), %.1f ms\nRMSE %.5f, PSNR %.1f dB\n(reference %d spp)",
                      nearest->configuration.c_str(), nearest->samples_per_pixel, nearest->passes,
                      nearest->passes == 1 ? "pass" : "passes", nearest->render_ms,
                      nearest->error->rmse, nearest->error->psnr_db, nearest->reference_spp);

  const AccuracyPoint* shown = nullptr;  // the configuration on screen, most passes
  for (const AccuracyPoint& p : points)
    if (p.configuration == session.configuration() && (!shown || p.passes > shown->passes))
      shown = &p;
  ImGui::PushTextWrapPos(0.0f);
  ImGui::Text("orange, on screen: %s", session.configuration().c_str());
  ImGui::PopTextWrapPos();
  if (shown && shown->error)
    ImGui::Text("%d spp: %.1f ms, RMSE %.5f (%.1f dB)", shown->samples_per_pixel, shown->render_ms,
                shown->error->rmse, shown->error->psnr_db);
  else
    ImGui::TextColored(kDimColour, "error: when the reference has a pass");
  ImGui::TextColored(kDimColour, "%zu points, %d awaiting the reference", points.size(), waiting);
}

}  // namespace

void style_viewer_panel() {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.ItemSpacing = ImVec2(6.0f, 3.0f);
  style.FramePadding = ImVec2(4.0f, 2.0f);
  style.WindowPadding = ImVec2(6.0f, 6.0f);
}

PanelActions draw_viewer_panel(ViewerSession& session, DisplaySettings& display,
                               const ScreenRect& rect, const PanelStatus& status,
                               std::string& scene_field, SeeWhy& see_why) {
  PanelActions actions;
  ImGui::SetNextWindowPos(ImVec2(float(rect.x), float(rect.y)));
  ImGui::SetNextWindowSize(ImVec2(float(rect.width), float(rect.height)));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("tracelab", nullptr, flags)) {
    char draws[48];
    if (status.ui_frames_per_second > 0.0f)
      std::snprintf(draws, sizeof draws, "UI %.0f draws/s", status.ui_frames_per_second);
    else
      std::snprintf(draws, sizeof draws, "UI idle");
    ImGui::TextColored(kDimColour, "%s (it draws only on a change)   %dx%d%s", draws,
                       session.request().width, session.request().height,
                       session.previewing() ? " preview" : "");
    if (ImGui::Button("save screenshot (F12)")) actions.screenshot = true;
    ImGui::SameLine();
    ImGui::TextColored(
        kDimColour, "%s",
        status.screenshot_pending ? "when the frame completes..." : "image + window PNGs");
    // Always kScreenshotLines lines, each cut to the panel's width (the whole
    // text as its tooltip), so a save never pushes the controls down.
    std::string_view message = status.screenshot_message;
    for (int line = 0; line < kScreenshotLines; ++line) {
      const size_t end = line + 1 < kScreenshotLines ? message.find('\n') : std::string_view::npos;
      std::string text(message.substr(0, end));
      std::replace(text.begin(), text.end(), '\n', ' ');  // the last line holds the rest
      message = end == std::string_view::npos ? std::string_view{} : message.substr(end + 1);
      const bool failed = text.rfind("saved ", 0) != 0 && !text.empty();
      elided_text(text, failed ? kErrorColour : ImGui::GetStyleColorVec4(ImGuiCol_Text));
    }
    ImGui::PushItemWidth(-110.0f);
    if (ImGui::CollapsingHeader("Stage", ImGuiTreeNodeFlags_DefaultOpen)) stage_section(session);
    if (ImGui::CollapsingHeader("Accuracy")) accuracy_section(session);
    if (ImGui::CollapsingHeader("Resolution")) resolution_section(session);
    if (ImGui::CollapsingHeader("Frame", ImGuiTreeNodeFlags_DefaultOpen)) frame_section(session);
    if (ImGui::CollapsingHeader("Speed vs accuracy", ImGuiTreeNodeFlags_DefaultOpen))
      speed_accuracy_section(session);
    if (ImGui::CollapsingHeader("Results")) results_section(session);
    if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen))
      scene_section(session, actions, scene_field);
    if (ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen))
      camera_section(session, actions);
    if (ImGui::CollapsingHeader(lights_header(session).c_str())) lights_section(session);
    if (ImGui::CollapsingHeader("Views")) views_section(session);
    if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen))
      display_section(display, session);
    if (ImGui::CollapsingHeader("See why", ImGuiTreeNodeFlags_DefaultOpen))
      see_why_section(see_why, session);
    ImGui::PopItemWidth();
  }
  ImGui::End();
  return actions;
}

}  // namespace tracelab::display
