#include "app/display/viewer_display.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>

#include "app/display/gl_api.h"

namespace tracelab::display {
namespace {

uint32_t largest(const std::vector<uint32_t>& values) {
  return values.empty() ? 0 : *std::max_element(values.begin(), values.end());
}

}  // namespace

ViewerDisplay::ViewerDisplay() = default;

double ViewerDisplay::upload(const ViewerSession& session, const ViewerSession::Update& update) {
  const auto start = std::chrono::steady_clock::now();
  const tracer::Image& image = session.shown_image();
  const tracer::TraversalImage& costs = session.shown_costs();
  if (update.rows) texture_.upload_colour(image, update.rows->y0, update.rows->y1);
  // The cost texture only while the heat map shows: it is twice the colour's size.
  if (settings.heat_map) {
    const bool whole = !uploaded_heat_ || uploaded_channel_ != settings.heat_channel;
    if (whole)
      texture_.upload_cost(costs, settings.heat_channel, 0, costs.height);
    else if (update.rows)
      texture_.upload_cost(costs, settings.heat_channel, update.rows->y0, update.rows->y1);
    if (whole || update.rows)
      max_cost_ =
          largest(settings.heat_channel == CostChannel::boxes ? costs.boxes : costs.triangles);
    uploaded_heat_ = true;
    uploaded_channel_ = settings.heat_channel;
  } else {
    uploaded_heat_ = false;
  }
  const double upload_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  compare_.upload(session);  // its own work, not the frame's upload the panel times
  return upload_ms;
}

PanelActions ViewerDisplay::draw(ViewerSession& session, int width, int height,
                                 const PanelStatus& status) {
  layout_ = layout_window(width, height, std::min(kPanelWidth, width / 2));
  const tracer::Image& image = session.shown_image();
  image_rect_ = fit_image(layout_.image_area, image.width, image.height);

  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  // The A/B controls first: they take the column's bottom, the panel the rest.
  ScreenRect panel = layout_.panel;
  panel.height -= compare_panel_.draw(compare_.comparison, session, layout_.panel, image_rect_);
  const PanelActions actions = draw_viewer_panel(session, settings, panel, status, scene_field);
  ImGui::Render();

  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (!compare_.draw_image(pass_, texture_, image_rect_, height, settings))
    pass_.draw(texture_, image_rect_, height, settings, max_cost_);
  glViewport(0, 0, width, height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return actions;
}

}  // namespace tracelab::display
