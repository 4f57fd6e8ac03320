#include "app/display/views_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <string>
#include <vector>

namespace tracelab::display {
namespace {

const ImVec4 kDimColour{0.65f, 0.65f, 0.7f, 1.0f};
const ImVec4 kErrorColour{1.0f, 0.45f, 0.4f, 1.0f};
constexpr float kListHeight = 80.0f;  // pixels: about four names

}  // namespace

void views_section(ViewerSession& session) {
  static std::string name;      // the name field
  static std::string selected;  // the view picked last
  ViewBookmarks& bookmarks = session.bookmarks;
  const std::vector<NamedView> views = bookmarks.all();
  if (ImGui::BeginListBox("##views", ImVec2(-1.0f, kListHeight))) {
    for (const NamedView& view : views) {
      const bool builtin = bookmarks.builtin(view.name);
      const std::string label = view.name + (builtin ? "  (built-in)" : "");
      if (ImGui::Selectable(label.c_str(), view.name == selected)) {
        selected = view.name;
        name = builtin ? "" : view.name;
        session.camera = view.camera;
      }
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("eye %.3f, %.3f, %.3f\ntarget %.3f, %.3f, %.3f\nfov %.1f",
                          view.camera.eye.x, view.camera.eye.y, view.camera.eye.z,
                          view.camera.target.x, view.camera.target.y, view.camera.target.z,
                          view.camera.vertical_fov_degrees);
    }
    ImGui::EndListBox();
  }
  ImGui::SetNextItemWidth(-150.0f);
  const bool entered =
      ImGui::InputTextWithHint("##view_name", "name", &name, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("save view") || entered) {
    if (bookmarks.save(name, session.shown_camera())) selected = name;
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(selected.empty() || bookmarks.builtin(selected));
  if (ImGui::Button("delete") && bookmarks.remove(selected)) selected.clear();
  ImGui::EndDisabled();
  const std::string& message = bookmarks.message();
  ImGui::PushTextWrapPos(0.0f);
  if (!message.empty())
    ImGui::TextColored(bookmarks.failed() ? kErrorColour : kDimColour, "%s", message.c_str());
  else if (bookmarks.path().empty())
    ImGui::TextColored(kDimColour, "to save views: tracelab view --view-file FILE");
  ImGui::PopTextWrapPos();
}

}  // namespace tracelab::display
