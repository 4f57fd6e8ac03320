#include "app/display/elided_text.h"

namespace tracelab::display {

void elided_text(const std::string& text, const ImVec4& colour) {
  const float room = ImGui::GetContentRegionAvail().x;
  if (text.empty() || ImGui::CalcTextSize(text.c_str()).x <= room) {
    ImGui::TextColored(colour, "%s", text.c_str());  // an empty line keeps its height too
    return;
  }
  // Drop characters from the middle until "start...end" fits.
  const std::string dots = "...";
  size_t keep = text.size();
  std::string shown;
  while (keep > 0) {
    --keep;
    const size_t head = keep / 3, tail = keep - head;  // the end (a file name) matters more
    shown = text.substr(0, head) + dots + text.substr(text.size() - tail);
    if (ImGui::CalcTextSize(shown.c_str()).x <= room) break;
  }
  ImGui::TextColored(colour, "%s", shown.c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
}

}  // namespace tracelab::display
