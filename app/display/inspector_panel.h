#pragma once
// The ImGui side of "see why" (see_why.h): the panel's section (BVH overlay
// on or off, its depth range, how to inspect), the Inspector window (the
// inspected pixel's ray tree, and side by side for every structure the boxes
// and triangles each ray tested, the structure on screen highlighted), and
// on the image the inspected pixel's marker and the visit order of the boxes
// its ray visited.
#include <glm/mat4x4.hpp>
#include <optional>

#include "app/display/screen_rect.h"
#include "app/display/see_why.h"
#include "app/viewer/viewer_session.h"

namespace tracelab::display {

// The marker's colour, drawn unblended in its middle (tests look for it).
inline constexpr Colour kMarkerColour{0, 255, 0};
// The first this many visited boxes get their number on the image.
inline constexpr size_t kNumberedVisits = 24;

// Inside the panel's window, under its own header.
void see_why_section(SeeWhy& see_why, const ViewerSession& session);

// The Inspector window over the top of the image area, while there is an
// inspection (or one is running); its close button clears it.
void draw_inspector_window(SeeWhy& see_why, const ViewerSession& session,
                           const ScreenRect& image_area);

// On ImGui's background list, over the image and under the windows. The
// marker sits where the inspected pixel is in the frame on screen;
// world_to_clip is the frame's camera (nullopt: no numbers).
void draw_inspection_marks(const SeeWhy& see_why, const ScreenRect& image_rect,
                           const std::optional<glm::mat4>& world_to_clip);

}  // namespace tracelab::display
