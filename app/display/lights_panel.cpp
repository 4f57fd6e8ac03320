#include "app/display/lights_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tracer/geometry/coordinate_range.h"

namespace tracelab::display {
namespace {

const ImVec4 kDimColour{0.65f, 0.65f, 0.7f, 1.0f};
const ImVec4 kErrorColour{1.0f, 0.45f, 0.4f, 1.0f};
// A drag's speed: a scene's size per 1000 pixels, an intensity's 1 per 100.
constexpr float kPositionDragFraction = 1e-3f;
constexpr float kIntensityDragSpeed = 0.01f;
constexpr float kIntensitySliderMax = 4.0f;  // beyond: type it (Ctrl+click), up to 1e6

const char* origin_text(ViewerSession::LightOrigin origin) {
  switch (origin) {
    case ViewerSession::LightOrigin::command_line:
      return "from the command line (--light)";
    case ViewerSession::LightOrigin::fitted:
      return "the scene's default light, fitted to its first view";
    case ViewerSession::LightOrigin::edited:
      return "edited here";
  }
  return "";
}

const char* origin_word(ViewerSession::LightOrigin origin) {
  switch (origin) {
    case ViewerSession::LightOrigin::command_line:
      return "--light";
    case ViewerSession::LightOrigin::fitted:
      return "default";
    case ViewerSession::LightOrigin::edited:
      return "edited";
  }
  return "";
}

}  // namespace

std::string lights_header(const ViewerSession& session) {
  std::string header = "Lights: " + std::to_string(session.lights().size()) + ", " +
                       origin_word(session.light_origin());
  if (session.headlight()) header += " + headlight";
  return header + "###Lights";
}

void lights_section(ViewerSession& session) {
  static std::string refused;  // the last edit out of range, shown until the next one
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(kDimColour, "%s", origin_text(session.light_origin()));
  ImGui::PopTextWrapPos();
  const tracer::Scene* scene = session.scene();
  const float size = scene ? std::max(glm::length(scene->bounds().extent()), 1e-6f) : 1.0f;
  const float limit = tracer::kMaxViewCoordinate;
  std::optional<size_t> remove;
  for (size_t i = 0; i < session.lights().size(); ++i) {
    ImGui::PushID(int(i));
    tracer::PointLight light = session.lights()[i];
    ImGui::Text("light %zu", i + 1);
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) remove = i;
    bool changed = ImGui::DragFloat3("position", &light.position.x, kPositionDragFraction * size,
                                     -limit, limit, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    changed |= ImGui::DragFloat("intensity", &light.intensity, kIntensityDragSpeed, 0.0f,
                                kIntensitySliderMax, "%.2f");
    if (changed) {
      refused = session.set_light(i, light)
                    ? ""
                    : "light " + std::to_string(i + 1) +
                          ": the position must lie within +-4e12 and the intensity from 0 to 1e6";
    }
    ImGui::PopID();
  }
  if (remove) session.remove_light(*remove);
  if (ImGui::Button("add light")) session.add_light();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("a key light near the eye, up and to the left");
  ImGui::SameLine();
  bool headlight = session.headlight();
  float intensity = session.headlight_intensity();
  bool changed = ImGui::Checkbox("headlight", &headlight);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("one more light at the eye, moving with it");
  if (headlight) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1.0f);
    changed |= ImGui::DragFloat("##headlight_intensity", &intensity, kIntensityDragSpeed, 0.0f,
                                kIntensitySliderMax, "%.2f");
  }
  if (changed && !session.set_headlight(headlight, intensity))
    refused = "headlight: the intensity must be from 0 to 1e6";
  const std::vector<tracer::PointLight> in_use = session.lights_in_use();
  if (in_use.empty())
    ImGui::TextColored(kDimColour, "no light: ambient only");
  else if (session.headlight())
    ImGui::TextColored(kDimColour, "headlight at %.3f, %.3f, %.3f", in_use.back().position.x,
                       in_use.back().position.y, in_use.back().position.z);
  if (!refused.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "%s", refused.c_str());
    ImGui::PopTextWrapPos();
  }
}

}  // namespace tracelab::display
