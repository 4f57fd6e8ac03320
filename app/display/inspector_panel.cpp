#include "app/display/inspector_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/io/ray_tree_text.h"
#include "tracer/image/display_encoding.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab::display {
namespace {

const ImVec4 kDimColour{0.65f, 0.65f, 0.7f, 1.0f};
const ImVec4 kErrorColour{1.0f, 0.45f, 0.4f, 1.0f};
const ImVec4 kCurrentColour{1.0f, 0.72f, 0.3f, 1.0f};  // the structure on screen
const ImU32 kCurrentCellColour = IM_COL32(255, 150, 30, 45);

ImU32 im_colour(const Colour& c, int alpha = 255) { return IM_COL32(c.r, c.g, c.b, alpha); }

// The structures in the table's order: the one on screen first, then the
// others in the table's order.
std::vector<size_t> column_order(const tracer::PixelInspection& inspection) {
  std::vector<size_t> order;
  for (size_t k = 0; k < inspection.structures.size(); ++k)
    if (inspection.settings.accel == inspection.structures[k].kind->name) order.push_back(k);
  for (size_t k = 0; k < inspection.structures.size(); ++k)
    if (inspection.settings.accel != inspection.structures[k].kind->name) order.push_back(k);
  return order;
}

// The pixel's ray tree and, side by side, each structure's cell per ray.
void inspection_table(SeeWhy& see_why, const tracer::PixelInspection& inspection,
                      const tracer::Scene& scene) {
  const std::vector<tracer::TracedRay>& rays = inspection.tree.rays();
  const auto& structures = inspection.structures;
  const std::vector<size_t> order = column_order(inspection);
  const int columns = 3 + int(structures.size());
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_ScrollX | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("rays", columns, flags, ImVec2(0.0f, ImGui::GetContentRegionAvail().y)))
    return;
  ImGui::TableSetupScrollFreeze(2, 1);
  ImGui::TableSetupColumn("#");
  ImGui::TableSetupColumn("ray");
  ImGui::TableSetupColumn("found (what the shader saw)");
  std::vector<std::string> names;
  for (size_t k : order) {
    const bool current = inspection.settings.accel == structures[k].kind->name;
    names.push_back(std::string(structures[k].kind->name) + (current ? " (on screen)" : ""));
    ImGui::TableSetupColumn(names.back().c_str());
  }
  // The header row by hand: the structure on screen in its colour.
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  for (int c = 0; c < columns; ++c) {
    ImGui::TableSetColumnIndex(c);
    const bool current =
        c >= 3 && inspection.settings.accel == structures[order[size_t(c - 3)]].kind->name;
    if (current) ImGui::PushStyleColor(ImGuiCol_Text, kCurrentColour);
    ImGui::TableHeader(ImGui::TableGetColumnName(c));
    if (current) ImGui::PopStyleColor();
  }
  for (size_t i = 0; i < rays.size(); ++i) {
    const tracer::TracedRay& r = rays[i];
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    char label[24];  // any size_t
    std::snprintf(label, sizeof label, "%zu", i);
    // Picking a row shows that ray's visited boxes on the image.
    if (ImGui::Selectable(
            label, see_why.overlay.ray == int(i),
            ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowItemOverlap))
      see_why.overlay.ray = see_why.overlay.ray == int(i) ? -1 : int(i);
    ImGui::TableSetColumnIndex(1);
    int level = 0;
    for (int p = r.parent; p != tracer::kNoParent; p = rays[size_t(p)].parent) ++level;
    ImGui::Text("%*s%s", 2 * level, "", tracer::ray_kind_name(r.kind));
    ImGui::TableSetColumnIndex(2);
    ImGui::TextUnformatted(found_text(scene, inspection.tree, structures, i).c_str());
    for (size_t c = 0; c < order.size(); ++c) {
      const size_t k = order[c];
      ImGui::TableSetColumnIndex(3 + int(c));
      if (inspection.settings.accel == structures[k].kind->name)
        ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, kCurrentCellColour);
      const RetraceCell cell = retrace_cell(structures[k], r, i);
      ImGui::Text("%s/%s %s", cell.boxes.c_str(), cell.triangles.c_str(), cell.found.c_str());
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s: %s boxes and %s triangles tested, %zu boxes visited; found %s",
                          structures[k].kind->name, cell.boxes.c_str(), cell.triangles.c_str(),
                          structures[k].rays[i].visited.size(), cell.found.c_str());
    }
  }
  ImGui::EndTable();
}

}  // namespace

void see_why_section(SeeWhy& see_why, const ViewerSession& session) {
  OverlaySettings& o = see_why.overlay;
  ImGui::Checkbox("BVH overlay", &o.boxes);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the structure's boxes over the image, coloured by depth (blue to red)");
  ImGui::BeginDisabled(!o.boxes);
  const int deepest =
      see_why.tree.boxes().boxes.empty() ? kMaxOverlayDepth : see_why.tree.boxes().max_depth();
  ImGui::SliderInt("from depth", &o.min_depth, 0, deepest, "%d", ImGuiSliderFlags_AlwaysClamp);
  ImGui::SliderInt("to depth", &o.max_depth, 0, deepest, "%d", ImGuiSliderFlags_AlwaysClamp);
  o.max_depth = std::max(o.max_depth, o.min_depth);
  ImGui::EndDisabled();
  if (o.boxes) {
    const StructureBoxes& tree = see_why.tree;
    if (tree.listing())
      ImGui::TextColored(kDimColour, "listing %s's boxes...", session.request().accel.c_str());
    else if (!tree.error().empty())
      ImGui::TextColored(kErrorColour, "%s", tree.error().c_str());
    else if (!tree.has_tree())
      ImGui::TextColored(kDimColour, "%s has no boxes: no tree (octree, sah and wide have one)",
                         tree.structure().c_str());
    else
      ImGui::TextColored(kDimColour, "%s: %zu boxes, depth 0..%d", tree.structure().c_str(),
                         tree.boxes().boxes.size(), tree.boxes().max_depth());
  }
  ImGui::Checkbox("visited boxes of the inspected ray", &o.visited);
  ImGui::TextColored(kDimColour, "left-click the image: inspect that pixel");
}

void draw_inspector_window(SeeWhy& see_why, const ViewerSession& session,
                           const ScreenRect& image_area) {
  const PixelInspector& inspector = see_why.inspector;
  if (!inspector.requested()) return;
  const float width = std::min(float(image_area.width) - 16.0f, 900.0f);
  ImGui::SetNextWindowPos(ImVec2(float(image_area.x) + 8.0f, float(image_area.y) + 8.0f),
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::max(width, 200.0f), 270.0f), ImGuiCond_FirstUseEver);
  bool open = true;
  if (ImGui::Begin("Inspector", &open, ImGuiWindowFlags_NoSavedSettings)) {
    const auto [x, y] = *inspector.requested();
    const std::optional<tracer::PixelInspection>& result = inspector.result();
    if (inspector.busy()) {
      ImGui::Text("pixel %d,%d: inspecting... (every structure is built, each ray traced alone)", x,
                  y);
    } else if (!inspector.error().empty()) {
      ImGui::TextColored(kErrorColour, "pixel %d,%d: %s", x, y, inspector.error().c_str());
    }
    if (result && session.scene() && !inspector.busy()) {
      const tracer::RenderSettings& s = result->settings;
      const tracer::RayCounts counts = result->tree.counts();
      const glm::vec3 c = result->tree.radiance;
      ImGui::Text(
          "pixel %d,%d of %dx%d, %s, %d bounces: RGB %d %d %d; rays %llu primary, %llu "
          "shadow, %llu secondary",
          result->x, result->y, s.width, s.height, s.accel.c_str(), s.bounces,
          tracer::encode_channel(c.r), tracer::encode_channel(c.g), tracer::encode_channel(c.b),
          (unsigned long long)counts.primary, (unsigned long long)counts.shadow,
          (unsigned long long)counts.secondary);
      const bool stale = !(s == session.request());
      ImGui::TextColored(kDimColour,
                         "cells: boxes/triangles tested, triangle found (* differs, occl = "
                         "occluded, - not counted); row: its visited boxes on the image%s",
                         stale ? "; the view changed since (click again)" : "");
      inspection_table(see_why, *result, *session.scene());
    }
  }
  ImGui::End();
  if (!open) see_why.inspector.clear();
}

void draw_inspection_marks(const SeeWhy& see_why, const ScreenRect& image_rect,
                           const std::optional<glm::mat4>& world_to_clip) {
  const std::optional<tracer::PixelInspection>& result = see_why.inspector.result();
  if (!result || image_rect.width <= 0) return;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const tracer::RenderSettings& s = result->settings;
  // The visit order's numbers at the boxes' centres, in front of the eye.
  if (see_why.overlay.visited && world_to_clip && result->current()) {
    const tracer::VisitedBoxes visits = shown_visits(*result, see_why.overlay.ray);
    const tracer::TreeBoxes& boxes = result->current()->boxes;
    for (size_t k = 0; k < std::min(visits.size(), kNumberedVisits); ++k) {
      const glm::vec3 centre = boxes.boxes[visits[k]].box.center();
      const glm::vec4 clip = *world_to_clip * glm::vec4(centre, 1.0f);
      if (!(clip.w > 0.0f) || clip.z < -clip.w) continue;
      const float px = (clip.x / clip.w + 1.0f) * 0.5f * float(image_rect.width);
      const float py = (1.0f - clip.y / clip.w) * 0.5f * float(image_rect.height);
      if (px < 0 || py < 0 || px > float(image_rect.width) || py > float(image_rect.height))
        continue;
      char number[16];
      std::snprintf(number, sizeof number, "%zu", k + 1);
      const ImVec2 at(float(image_rect.x) + px, float(image_rect.y) + py);
      const ImVec2 size = ImGui::CalcTextSize(number);
      draw->AddRectFilled(ImVec2(at.x - 1, at.y - 1), ImVec2(at.x + size.x + 1, at.y + size.y),
                          IM_COL32(0, 0, 0, 170));
      draw->AddText(at, im_colour(visit_colour(k, visits.size())), number);
    }
  }
  // A cross of four bars around the pixel, which itself stays visible.
  const auto [cx, cy] = window_point_of(image_rect, s.width, s.height, float(result->x) + 0.5f,
                                        float(result->y) + 0.5f);
  const float gap = 3.0f, length = 9.0f, half = 1.5f;
  const ImU32 colour = im_colour(kMarkerColour);
  const ImU32 outline = IM_COL32(0, 0, 0, 255);
  const auto bar = [&](float x0, float y0, float x1, float y1) {
    draw->AddRectFilled(ImVec2(x0 - 1, y0 - 1), ImVec2(x1 + 1, y1 + 1), outline);
    draw->AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y1), colour);
  };
  bar(cx - gap - length, cy - half, cx - gap, cy + half);
  bar(cx + gap, cy - half, cx + gap + length, cy + half);
  bar(cx - half, cy - gap - length, cx + half, cy - gap);
  bar(cx - half, cy + gap, cx + half, cy + gap + length);
}

}  // namespace tracelab::display
