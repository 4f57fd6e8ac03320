#include "app/display/viewer_display.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <glm/geometric.hpp>
#include <optional>

#include "app/display/gl_api.h"
#include "app/display/inspector_panel.h"
#include "tracer/base/error.h"
#include "tracer/geometry/camera.h"
#include "tracer/render/renderer.h"

namespace tracelab::display {
namespace {

uint32_t largest(const std::vector<uint32_t>& values) {
  return values.empty() ? 0 : *std::max_element(values.begin(), values.end());
}

}  // namespace

ViewerDisplay::ViewerDisplay() = default;

bool ViewerDisplay::inspect_at(ViewerSession& session, double x, double y) {
  const tracer::RenderSettings& frame = session.request();
  const auto pixel = image_pixel_at(image_rect_, frame.width, frame.height, x, y);
  if (!pixel || !session.scene()) return false;
  see_why.inspector.inspect(session.shared_scene(), frame, pixel->first, pixel->second);
  return true;
}

void ViewerDisplay::inspect_pixel(ViewerSession& session, int x, int y) {
  tracer::validate_pixel(session.request(), x, y, "--inspect");
  see_why.inspector.inspect(session.shared_scene(), session.request(), x, y);
}

namespace {

// The frame's camera as world_to_clip, or nullopt when it cannot be made (a
// camera the tracer refuses, no frame yet).
std::optional<glm::mat4> frame_world_to_clip(const ViewerSession& session) {
  const tracer::RenderSettings& frame = session.request();
  if (!session.scene() || frame.width <= 0 || frame.height <= 0) return std::nullopt;
  try {
    const tracer::CameraSettings settings = session.shown_camera();
    const tracer::Camera camera(settings, frame.width, frame.height);
    // Near enough for any box in front of the eye to show, far enough for
    // float depth: a thousandth of the distance to the target.
    const float near = 1e-3f * std::max(glm::length(settings.target - settings.eye), 1e-6f);
    return camera.world_to_clip(near);
  } catch (const tracer::InputError&) {
    return std::nullopt;
  }
}

}  // namespace

double ViewerDisplay::upload(const ViewerSession& session, const ViewerSession::Update& update) {
  const auto start = std::chrono::steady_clock::now();
  const tracer::TraversalImage& costs = session.shown_costs();
  upload_colour(session, update);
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
  compare_.upload(session, settings.tone);  // its own work, not the frame's upload the panel times
  return upload_ms;
}

void ViewerDisplay::upload_colour(const ViewerSession& session,
                                  const ViewerSession::Update& update) {
  const tracer::Image& image = session.shown_image();
  std::optional<TonedFrame::Rows> rows;
  if (update.rows) rows = TonedFrame::Rows{update.rows->y0, update.rows->y1};
  if (settings.tone != uploaded_tone_) rows = TonedFrame::Rows{0, image.height};
  uploaded_tone_ = settings.tone;
  if (settings.tone.is_default()) {
    if (rows) texture_.upload_colour(image, rows->y0, rows->y1);
  } else if (const auto changed =
                 toned_.update(image, session.shown_linear(), settings.tone, rows)) {
    texture_.upload_colour(toned_.image(), changed->y0, changed->y1);
  }
}

PanelActions ViewerDisplay::draw(ViewerSession& session, int width, int height,
                                 const PanelStatus& status) {
  layout_ = layout_window(width, height, std::min(kPanelWidth, width / 2));
  const tracer::Image& image = session.shown_image();
  image_rect_ = fit_image(layout_.image_area, image.width, image.height);

  see_why.inspector.update();
  if (see_why.overlay.boxes) see_why.tree.update(session.shared_scene(), session.request());
  const std::optional<glm::mat4> world_to_clip = frame_world_to_clip(session);

  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  // The A/B controls first: they take the column's bottom, the panel the rest.
  ScreenRect panel = layout_.panel;
  panel.height -= compare_panel_.draw(compare_.comparison, session, layout_.panel, image_rect_);
  const PanelActions actions =
      draw_viewer_panel(session, settings, panel, status, scene_field, see_why);
  draw_inspector_window(see_why, session, layout_.image_area);
  draw_inspection_marks(see_why, image_rect_, world_to_clip);
  ImGui::Render();

  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (!compare_.draw_image(pass_, texture_, image_rect_, height, settings))
    pass_.draw(texture_, image_rect_, height, settings, max_cost_);
  if (world_to_clip)
    box_overlay_.draw(image_rect_, height, *world_to_clip, see_why.tree, see_why.inspector,
                      see_why.overlay);
  glViewport(0, 0, width, height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return actions;
}

}  // namespace tracelab::display
