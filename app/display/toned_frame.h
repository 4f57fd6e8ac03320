#pragma once
// The frame's bytes as the display shows them: tone mapped on the CPU
// (tracer/image/tone_mapping.h), so the screen, `render --exposure/--tonemap/
// --gamma` and the viewer's screenshots are the same bytes; the shader only
// shows them. A whole frame is mapped from its linear radiance; rows of a
// frame still rendering have only their bytes, read back through
// tracer::tone_map_table_for_bytes until the frame completes. With the
// default settings the tracer's own bytes pass through untouched.
#include <array>
#include <cstdint>
#include <optional>

#include "tracer/image/float_image.h"
#include "tracer/image/image.h"
#include "tracer/image/tone_mapping.h"

namespace tracelab::display {

class TonedFrame {
 public:
  // Rows y0 <= y < y1 of `traced` (whose radiance is *linear when not null)
  // mapped with tone; all of them when tone or the size changed since the
  // last call. Returns the rows that changed in image(), if any.
  struct Rows {
    int y0 = 0, y1 = 0;
  };
  std::optional<Rows> update(const tracer::Image& traced, const tracer::FloatImage* linear,
                             const tracer::ToneMapping& tone, std::optional<Rows> changed);
  const tracer::Image& image() const { return image_; }

 private:
  tracer::Image image_;
  tracer::ToneMapper mapper_{tracer::ToneMapping{}};
  std::array<uint8_t, 256> byte_table_{};
  bool has_tone_ = false;
};

// An image that has only its bytes (the A/B comparison's B frame) mapped
// with tone through tracer::tone_map_table_for_bytes.
tracer::Image tone_map_bytes(const tracer::Image& traced, const tracer::ToneMapping& tone);

}  // namespace tracelab::display
