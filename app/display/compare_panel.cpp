#include "app/display/compare_panel.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "app/display/choice_radios.h"
#include "app/display/compare_display.h"
#include "app/viewer/image_difference.h"

namespace tracelab::display {
namespace {

const ImVec4 kDimColour{0.65f, 0.65f, 0.7f, 1.0f};
const ImVec4 kWarningColour{1.0f, 0.8f, 0.35f, 1.0f};
constexpr float kDividerGrabPixels = 6.0f;  // how near the divider a left press grabs it
constexpr int kColourBarSteps = 64;
constexpr float kColourBarHeight = 14.0f;

ImU32 ramp_u32(float t) {
  const std::array<uint8_t, 3> c = ramp_colour(t);
  return IM_COL32(c[0], c[1], c[2], 255);
}

// The ramp from 0 to scale, with numbers at 0, a quarter, half, three quarters and the top.
void colour_bar(float scale) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x - 8.0f;
  const float left = origin.x + 4.0f;
  for (int i = 0; i < kColourBarSteps; ++i) {
    const float x0 = left + width * float(i) / kColourBarSteps;
    const float x1 = left + width * float(i + 1) / kColourBarSteps;
    draw->AddRectFilled(ImVec2(x0, origin.y), ImVec2(x1 + 0.5f, origin.y + kColourBarHeight),
                        ramp_u32((float(i) + 0.5f) / kColourBarSteps));
  }
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  for (int tick = 0; tick <= 4; ++tick) {
    const float x = left + width * float(tick) / 4.0f;
    draw->AddLine(ImVec2(x, origin.y + kColourBarHeight),
                  ImVec2(x, origin.y + kColourBarHeight + 3), text);
    char label[32];
    std::snprintf(label, sizeof label, "%.3g", double(scale) * tick / 4.0);
    const float w = ImGui::CalcTextSize(label).x;
    draw->AddText(ImVec2(std::clamp(x - w / 2.0f, left, left + width - w),
                         origin.y + kColourBarHeight + 3.0f),
                  text, label);
  }
  ImGui::Dummy(ImVec2(width, kColourBarHeight + 3.0f + ImGui::GetTextLineHeight()));
}

// Text on a dark box at (x, y), right-aligned to x when right is set.
void label(ImDrawList* draw, float x, float y, const char* text, bool right, ImU32 colour) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  const float left = right ? x - size.x - 4.0f : x;
  draw->AddRectFilled(ImVec2(left, y), ImVec2(left + size.x + 4.0f, y + size.y + 2.0f),
                      IM_COL32(0, 0, 0, 170));
  draw->AddText(ImVec2(left + 2.0f, y + 1.0f), colour, text);
}

}  // namespace

int ComparePanel::draw(FrameComparison& comparison, const ViewerSession& session,
                       const ScreenRect& column, const ScreenRect& image) {
  int height = 0;
  const float width = float(column.width);
  ImGui::SetNextWindowPos(ImVec2(float(column.x), float(column.y + column.height)),
                          ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0.0f), ImVec2(width, float(column.height)));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("Compare A (on screen) with B", nullptr, flags)) {
    choice_radios("mode", comparison.mode, compare_modes());
    choice_radios("B is", comparison.source, compare_sources());
    ImGui::SameLine();
    if (ImGui::Button("pin A as B")) {
      if (comparison.pin(session)) comparison.source = CompareSource::pinned;
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("keep the frame on screen (once complete) as B, with its label and view");
    if (comparison.mode != CompareMode::off) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::Text("A: %s", comparison.a_label().c_str());
      if (!comparison.b_label().empty()) ImGui::Text("B: %s", comparison.b_label().c_str());
      if (!comparison.comparable())
        ImGui::TextColored(kWarningColour, "%s (no difference shown)", comparison.reason().c_str());
      ImGui::PopTextWrapPos();
    }
    if (comparison.mode != CompareMode::off && comparison.comparable()) {
      const tracer::ImageError& e = comparison.error();
      if (std::isfinite(e.psnr_db))
        ImGui::Text("RMSE %.5f (%.1f dB), %ld of %ld pixels differ", e.rmse, e.psnr_db,
                    e.differing_pixels, e.pixels);
      else
        ImGui::Text("RMSE 0: identical");
    }
    ImGui::PushItemWidth(-110.0f);
    if (comparison.mode == CompareMode::split)
      ImGui::SliderFloat("divider", &comparison.split, 0.0f, 1.0f, "%.2f of the width",
                         ImGuiSliderFlags_AlwaysClamp);
    if (comparison.mode == CompareMode::toggle) {
      ImGui::Checkbox("show B (Tab)", &comparison.showing_b);
    }
    if (comparison.mode == CompareMode::difference) {
      choice_radios("scale", comparison.scale, difference_scales());
      ImGui::BeginDisabled(comparison.scale != DifferenceScale::fixed);
      ImGui::SliderFloat("top of ramp", &comparison.fixed_scale, kSmallestDifferenceScale, 1.0f,
                         "%.4f", ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
      ImGui::EndDisabled();
      if (comparison.comparable()) {
        ImGui::TextColored(kDimColour, "max |A-B| over R, G, B per pixel (display values 0..1)");
        colour_bar(comparison.shown_scale());
      }
    }
    ImGui::PopItemWidth();
    height = std::clamp(int(std::ceil(ImGui::GetWindowHeight())), 0, column.height);
  }
  ImGui::End();
  overlay(comparison, image);
  return height;
}

void ComparePanel::overlay(FrameComparison& comparison, const ScreenRect& image) {
  const ImGuiIO& io = ImGui::GetIO();
  // Tab flips A and B (into toggle mode from any other).
  if (!io.WantCaptureKeyboard && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Tab), false)) {
    if (comparison.mode != CompareMode::toggle) {
      comparison.mode = CompareMode::toggle;
      comparison.showing_b = true;
    } else {
      comparison.showing_b = !comparison.showing_b;
    }
  }
  if (comparison.mode == CompareMode::off || image.width <= 0) {
    dragging_divider_ = false;
    return;
  }
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const float left = float(image.x) + 4.0f, right = float(image.x + image.width) - 4.0f;
  const float top = float(image.y) + 4.0f;
  const ImU32 white = IM_COL32(255, 255, 255, 255);
  if (!comparison.comparable()) {
    label(draw, left, top, ("not comparable: " + comparison.reason()).c_str(), false,
          IM_COL32(255, 205, 90, 255));
    return;
  }
  switch (comparison.mode) {
    case CompareMode::split: {
      const float divider = float(image.x + split_pixel(comparison.split, image));
      const ImVec2 mouse = io.MousePos;
      const bool near = image.contains(int(mouse.x), int(mouse.y)) &&
                        std::fabs(mouse.x - divider) <= kDividerGrabPixels;
      if (ImGui::IsMouseClicked(0) && near && !io.WantCaptureMouse) dragging_divider_ = true;
      if (!ImGui::IsMouseDown(0)) dragging_divider_ = false;
      if (dragging_divider_)
        comparison.split = std::clamp((mouse.x - float(image.x)) / float(image.width), 0.0f, 1.0f);
      if (near || dragging_divider_) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
      draw->AddLine(ImVec2(divider - 1.0f, float(image.y)),
                    ImVec2(divider - 1.0f, float(image.y + image.height)), IM_COL32(0, 0, 0, 200));
      draw->AddLine(ImVec2(divider, float(image.y)), ImVec2(divider, float(image.y + image.height)),
                    white);
      label(draw, left, top, ("A: " + comparison.a_label()).c_str(), false, white);
      label(draw, right, top, ("B: " + comparison.b_label()).c_str(), true, white);
      break;
    }
    case CompareMode::toggle:
      label(draw, left, top,
            ((comparison.showing_b ? "B: " + comparison.b_label() : "A: " + comparison.a_label()) +
             "   (Tab flips)")
                .c_str(),
            false, white);
      break;
    case CompareMode::difference: {
      char text[96];
      std::snprintf(text, sizeof text, "|A - B|: white-yellow at %.3g, black at 0",
                    double(comparison.shown_scale()));
      label(draw, left, top, text, false, white);
      break;
    }
    case CompareMode::off:
      break;
  }
}

}  // namespace tracelab::display
