#pragma once
// "label  (o) a  (o) b": one radio button per row of a choice's name table,
// each row's summary as its tooltip. The panel and the A/B controls share it.
#include <imgui.h>

#include <span>

#include "tracer/base/name_table.h"

namespace tracelab::display {

template <class Value>
void choice_radios(const char* label, Value& value,
                   std::span<const tracer::NamedValue<Value>> rows) {
  ImGui::PushID(label);
  ImGui::TextUnformatted(label);
  for (const tracer::NamedValue<Value>& row : rows) {
    ImGui::SameLine();
    if (ImGui::RadioButton(row.name, value == row.value)) value = row.value;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", row.summary);
  }
  ImGui::PopID();
}

}  // namespace tracelab::display
