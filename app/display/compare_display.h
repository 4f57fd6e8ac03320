#pragma once
// The A/B comparison on the GPU: B's pixels and the false-colour difference
// as textures of their own, uploaded when the comparison changes, and drawn
// with the image pass in the comparison's mode (split, toggle, difference).
#include <algorithm>
#include <cmath>

#include "app/display/display_settings.h"
#include "app/display/frame_texture.h"
#include "app/display/image_pass.h"
#include "app/display/screen_rect.h"
#include "app/viewer/frame_comparison.h"
#include "app/viewer/viewer_session.h"

namespace tracelab::display {

class CompareDisplay {
 public:
  FrameComparison comparison;

  // After the session's update: brings the comparison up to date and
  // uploads B (tone mapped from its bytes, toned_frame.h) and the difference
  // when they or the tone changed.
  void upload(const ViewerSession& session, const tracer::ToneMapping& tone);
  // Draws the pair into rect in the comparison's mode. False when the
  // caller should draw A as always: comparison off, the heat map on, the
  // pair not comparable, or toggle showing A.
  bool draw_image(const ImagePass& pass, const FrameTexture& a, const ScreenRect& rect,
                  int window_height, const DisplaySettings& settings) const;

 private:
  FrameTexture b_;
  FrameTexture difference_;
  tracer::ToneMapping b_tone_;  // of B's texture
};

// The divider of a split at `split` (share of the width), in pixels from rect's left.
inline int split_pixel(float split, const ScreenRect& rect) {
  return std::clamp(int(std::lround(double(split) * double(rect.width))), 0, rect.width);
}

}  // namespace tracelab::display
