#pragma once
// How the frame is shown (never how it is traced): exposure, gamma and the
// heat map. The shader in shaders/image.frag applies it; display_colour() is
// the same transform on the CPU, for the tests.
#include <cmath>
#include <cstdint>

#include "app/display/frame_texture.h"

namespace tracelab::display {

inline constexpr float kTracerGamma = 2.2f;  // tracer::encode_channel's gamma

struct DisplaySettings {
  float exposure_stops = 0.0f;  // 0: as traced; +1 doubles the linear radiance
  float gamma = kTracerGamma;   // the display's gamma
  bool heat_map = false;        // show traversal cost instead of colour
  CostChannel heat_channel = CostChannel::triangles;

  // Exposure 0 and the tracer's own gamma: the bytes are shown as traced.
  bool identity() const { return exposure_stops == 0.0f && gamma == kTracerGamma; }
};

// What the shader's colour mode makes of one 8-bit channel.
inline uint8_t display_colour(uint8_t traced, const DisplaySettings& s) {
  if (s.identity()) return traced;
  const float linear = std::pow(traced / 255.0f, kTracerGamma) * std::exp2(s.exposure_stops);
  const float shown = std::pow(std::fmin(std::fmax(linear, 0.0f), 1.0f), 1.0f / s.gamma);
  return uint8_t(std::lround(shown * 255.0f));
}

}  // namespace tracelab::display
