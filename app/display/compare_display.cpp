#include "app/display/compare_display.h"

#include "app/display/toned_frame.h"

namespace tracelab::display {

void CompareDisplay::upload(const ViewerSession& session, const tracer::ToneMapping& tone) {
  const bool changed = comparison.update(session);
  if (!comparison.comparable() || (!changed && tone == b_tone_)) return;
  b_tone_ = tone;
  const tracer::Image& b = comparison.b_image();
  b_.upload_colour(tone_map_bytes(b, tone), 0, b.height);
  if (!changed) return;
  const tracer::Image& colours = comparison.difference_colours();
  difference_.upload_colour(colours, 0, colours.height);
}

bool CompareDisplay::draw_image(const ImagePass& pass, const FrameTexture& a,
                                const ScreenRect& rect, int window_height,
                                const DisplaySettings& settings) const {
  if (settings.heat_map || !comparison.comparable() || a.width() != b_.width() ||
      a.height() != b_.height())
    return false;
  switch (comparison.mode) {
    case CompareMode::off:
      return false;
    case CompareMode::split:
      pass.draw_split(a, b_, split_pixel(comparison.split, rect), rect, window_height);
      return true;
    case CompareMode::toggle:
      if (!comparison.showing_b) return false;
      pass.draw(b_, rect, window_height, settings, 0);
      return true;
    case CompareMode::difference:
      // The ramp's colours as computed: no exposure or gamma on a measurement.
      pass.draw(difference_, rect, window_height, DisplaySettings{}, 0);
      return true;
  }
  return false;
}

}  // namespace tracelab::display
