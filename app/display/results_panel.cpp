#include "app/display/results_panel.h"

#include <imgui.h>

#include <filesystem>
#include <string>
#include <system_error>

#include "app/viewer/view_reference.h"
#include "tracer/base/error.h"

namespace tracelab::display {
namespace {

const ImVec4 kErrorColour{1.0f, 0.45f, 0.4f, 1.0f};
const ImVec4 kDimColour{0.65f, 0.65f, 0.7f, 1.0f};

// What the last export wrote, or why it could not: one panel, one message.
struct ExportStatus {
  std::string message;
  bool failed = false;
};
ExportStatus export_status;

void export_csv(const ViewerSession& session) {
  std::error_code error;
  std::filesystem::path path = std::filesystem::current_path(error);
  path /= session.results_csv_name();
  try {
    write_results_csv(session.results(), path.string());
    export_status = {"wrote " + path.string(), false};
  } catch (const tracer::OutputError& e) {
    export_status = {e.what(), true};
  }
}

}  // namespace

void results_section(const ViewerSession& session) {
  const std::vector<const ResultRow*> rows =
      session.results().rows_of(session.scene_path(), view_of(session.request()));
  ImGui::TextColored(kDimColour, "this view: best / median of the last %zu frames, ms",
                     ResultsTable::kBest);
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV;
  if (ImGui::BeginTable("results", 4, flags)) {
    ImGui::TableSetupColumn("configuration", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("frames", ImGuiTableColumnFlags_WidthFixed, 40.0f);
    // "1234.5/1234.5" fits: the times must not be cut.
    ImGui::TableSetupColumn("wall", ImGuiTableColumnFlags_WidthFixed, 96.0f);
    ImGui::TableSetupColumn("CPU", ImGuiTableColumnFlags_WidthFixed, 96.0f);
    ImGui::TableHeadersRow();
    for (const ResultRow* row : rows) {
      const KBest wall = row->wall(), cpu = row->cpu();
      ImGui::TableNextColumn();
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextUnformatted(row->configuration.c_str());
      ImGui::PopTextWrapPos();
      ImGui::TableNextColumn();
      ImGui::Text("%d", row->frames);
      ImGui::TableNextColumn();
      ImGui::Text("%.1f/%.1f", wall.best_ms, wall.median_ms);
      ImGui::TableNextColumn();
      ImGui::Text("%.1f/%.1f", cpu.best_ms, cpu.median_ms);
    }
    ImGui::EndTable();
  }
  if (rows.empty()) ImGui::TextColored(kDimColour, "no complete frame of this view yet");
  ImGui::BeginDisabled(session.results().rows().empty());
  if (ImGui::Button("export CSV")) export_csv(session);
  ImGui::EndDisabled();
  ImGui::SameLine();
  const size_t all = session.results().rows().size();
  ImGui::TextColored(kDimColour, "%zu row%s, every view", all, all == 1 ? "" : "s");
  if (!export_status.message.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    if (export_status.failed)
      ImGui::TextColored(kErrorColour, "%s", export_status.message.c_str());
    else
      ImGui::TextUnformatted(export_status.message.c_str());
    ImGui::PopTextWrapPos();
  }
}

}  // namespace tracelab::display
