#include "app/display/toned_frame.h"

namespace tracelab::display {
namespace {

void map_byte_rows(const tracer::Image& traced, const std::array<uint8_t, 256>& table, int y0,
                   int y1, tracer::Image& out) {
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < traced.width; ++x) {
      const uint8_t* in = traced.pixel(x, y);
      uint8_t* p = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = table[in[c]];
      p[3] = in[3];
    }
}

}  // namespace

std::optional<TonedFrame::Rows> TonedFrame::update(const tracer::Image& traced,
                                                   const tracer::FloatImage* linear,
                                                   const tracer::ToneMapping& tone,
                                                   std::optional<Rows> changed) {
  if (!has_tone_ || !(mapper_.settings() == tone)) {
    mapper_ = tracer::ToneMapper(tone);
    byte_table_ = tracer::tone_map_table_for_bytes(tone);
    has_tone_ = true;
    changed = Rows{0, traced.height};
  }
  if (image_.width != traced.width || image_.height != traced.height) {
    image_ = tracer::Image(traced.width, traced.height);
    changed = Rows{0, traced.height};
  }
  if (!changed || changed->y1 <= changed->y0) return std::nullopt;
  if (linear && linear->width == traced.width && linear->height == traced.height)
    tracer::tone_map_rows(*linear, mapper_, changed->y0, changed->y1, image_);
  else
    map_byte_rows(traced, byte_table_, changed->y0, changed->y1, image_);
  return changed;
}

tracer::Image tone_map_bytes(const tracer::Image& traced, const tracer::ToneMapping& tone) {
  if (tone.is_default()) return traced;
  tracer::Image out(traced.width, traced.height);
  map_byte_rows(traced, tracer::tone_map_table_for_bytes(tone), 0, traced.height, out);
  return out;
}

}  // namespace tracelab::display
