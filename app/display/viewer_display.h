#pragma once
// One UI frame of the viewer, on whatever GL context is current: upload the
// rows the session took, clear, draw the image with the shader pass, draw the
// ImGui panel. The platform layer (GLFW in the app, none in the OSMesa test)
// has already started the ImGui frame's input; this calls the OpenGL3 backend.
#include <cstdint>
#include <optional>
#include <string>

#include "app/display/box_overlay.h"
#include "app/display/compare_display.h"
#include "app/display/compare_panel.h"
#include "app/display/display_settings.h"
#include "app/display/frame_texture.h"
#include "app/display/image_pass.h"
#include "app/display/screen_rect.h"
#include "app/display/see_why.h"
#include "app/display/toned_frame.h"
#include "app/display/viewer_panel.h"
#include "app/viewer/viewer_session.h"

namespace tracelab::display {

class ViewerDisplay {
 public:
  ViewerDisplay();  // needs a current GL 3.3 core context and ImGui's OpenGL3 backend set up

  // Uploads what update() reported; returns the upload's milliseconds.
  double upload(const ViewerSession& session, const ViewerSession::Update& update);
  // Draws the whole window (width x height pixels) and returns the panel's actions.
  PanelActions draw(ViewerSession& session, int width, int height, const PanelStatus& status);

  // Inspects the pixel of the frame on screen under the window point (x, y),
  // as a left click does; false when the point is not on the image.
  bool inspect_at(ViewerSession& session, double x, double y);
  // Inspects pixel (x, y) of the frame on screen (the scripted --inspect).
  // Throws InputError naming --inspect when it lies outside that frame.
  void inspect_pixel(ViewerSession& session, int x, int y);

  // Where the last draw put the image and the panel.
  const ScreenRect& image_rect() const { return image_rect_; }
  const WindowLayout& layout() const { return layout_; }

  DisplaySettings settings;
  std::string scene_field;  // the panel's file field
  // The A/B comparison (compare_panel.h): its mode, B, the divider, the scale.
  FrameComparison& comparison() { return compare_.comparison; }
  SeeWhy see_why;  // the inspector and the BVH overlay

 private:
  // The shown image's bytes, tone mapped when settings.tone asks (toned_frame.h).
  void upload_colour(const ViewerSession& session, const ViewerSession::Update& update);
  FrameTexture texture_;
  TonedFrame toned_;
  tracer::ToneMapping uploaded_tone_;  // of the colour texture
  ImagePass pass_;
  BoxOverlay box_overlay_;
  WindowLayout layout_;
  ScreenRect image_rect_;
  bool uploaded_heat_ = false;  // the cost texture holds the channel settings ask for
  CostChannel uploaded_channel_ = CostChannel::triangles;
  uint32_t max_cost_ = 0;
  CompareDisplay compare_;
  ComparePanel compare_panel_;
};

}  // namespace tracelab::display
