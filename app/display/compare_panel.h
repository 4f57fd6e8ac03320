#pragma once
// The A/B controls, docked at the bottom of the panel's column: the mode
// (off, split, toggle, difference), what B is (the view's reference or a
// pinned frame) and the pin button, the divider's slider, the difference's
// scale with its colour bar and numbers, and the RMSE of the pair on screen.
// Over the image it labels A and B and draws the divider, which the left
// mouse button drags; Tab flips A and B.
#include "app/display/screen_rect.h"
#include "app/viewer/frame_comparison.h"
#include "app/viewer/viewer_session.h"

namespace tracelab::display {

class ComparePanel {
 public:
  // column: the panel's whole column; image: where the image is. Returns
  // the pixels of the column's bottom the controls took (the panel gets the rest).
  int draw(FrameComparison& comparison, const ViewerSession& session, const ScreenRect& column,
           const ScreenRect& image);

 private:
  void overlay(FrameComparison& comparison, const ScreenRect& image);

  bool dragging_divider_ = false;
};

}  // namespace tracelab::display
