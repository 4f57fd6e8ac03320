#pragma once
// Where things go in the window, in pixels with the origin at the top left
// (as GLFW and ImGui count); the GL calls turn it bottom-up.
#include <algorithm>

namespace tracelab::display {

struct ScreenRect {
  int x = 0, y = 0;
  int width = 0, height = 0;
  bool contains(int px, int py) const {
    return px >= x && py >= y && px < x + width && py < y + height;
  }
  bool operator==(const ScreenRect&) const = default;
};

// The panel takes a column on the left; the image gets the rest.
struct WindowLayout {
  ScreenRect panel;
  ScreenRect image_area;
};

inline WindowLayout layout_window(int window_width, int window_height, int panel_width) {
  const int panel = std::clamp(panel_width, 0, window_width);
  return {{0, 0, panel, window_height}, {panel, 0, window_width - panel, window_height}};
}

// The largest rectangle with the image's aspect ratio inside area, centred.
// An image the area's size fills it exactly (one texel per pixel).
inline ScreenRect fit_image(const ScreenRect& area, int image_width, int image_height) {
  if (image_width <= 0 || image_height <= 0 || area.width <= 0 || area.height <= 0)
    return {area.x, area.y, 0, 0};
  int width = area.width;
  int height = int((long long)(area.width) * image_height / image_width);
  if (height > area.height) {
    height = area.height;
    width = int((long long)(area.height) * image_width / image_height);
  }
  width = std::max(width, 1);
  height = std::max(height, 1);
  return {area.x + (area.width - width) / 2, area.y + (area.height - height) / 2, width, height};
}

}  // namespace tracelab::display
