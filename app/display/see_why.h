#pragma once
// What the viewer shows of why a pixel looks as it does and what it cost
// (issue 13, "see why"): the pixel inspector (a left click on the image, or
// `view --inspect X,Y`), the BVH drawn over the image, and the boxes the
// inspected pixel's ray visited. The panel's "See why" section, the
// Inspector window (inspector_panel.h) and the overlay (box_overlay.h) share it.
#include <cmath>
#include <optional>
#include <utility>

#include "app/display/box_overlay.h"
#include "app/display/screen_rect.h"
#include "app/viewer/pixel_inspector.h"
#include "app/viewer/structure_boxes.h"

namespace tracelab::display {

struct SeeWhy {
  OverlaySettings overlay;
  PixelInspector inspector;
  StructureBoxes tree;  // listed only while overlay.boxes is on
};

// The pixel of a width x height image drawn into rect under the window point
// (wx, wy) (top-left origin, as GLFW reports the cursor); nullopt outside it.
// The image may be scaled into rect (resolution scale, previews, a fixed
// size letterboxed), so the mapping goes through rect's size.
inline std::optional<std::pair<int, int>> image_pixel_at(const ScreenRect& rect, int width,
                                                         int height, double wx, double wy) {
  if (rect.width <= 0 || rect.height <= 0 || width <= 0 || height <= 0) return std::nullopt;
  const double u = (wx - rect.x) / rect.width, v = (wy - rect.y) / rect.height;
  if (!(u >= 0.0 && u < 1.0 && v >= 0.0 && v < 1.0)) return std::nullopt;
  return std::pair{std::min(int(std::floor(u * width)), width - 1),
                   std::min(int(std::floor(v * height)), height - 1)};
}

// The window point at image point (px, py) (pixels from the image's top-left
// corner; a pixel's centre is x + 0.5).
inline std::pair<float, float> window_point_of(const ScreenRect& rect, int width, int height,
                                               float px, float py) {
  return {float(rect.x) + px * float(rect.width) / float(width),
          float(rect.y) + py * float(rect.height) / float(height)};
}

}  // namespace tracelab::display
