#pragma once
// From linear radiance to the 8-bit value shown, with a photographer's
// controls: exposure in stops (x 2^stops), a tone curve, and the display
// gamma. The defaults (0 stops, curve none, gamma 2.2) are exactly
// tracer::encode_channel, the bytes every frame has always had, and take its
// table path. The `render` flags (--exposure, --tonemap, --gamma), the
// viewer's display controls and its screenshots all go through ToneMapper,
// so a PNG rendered with some settings equals what the viewer shows with the
// same settings, byte for byte.
//
// Curves (tone_curves(), one name table for the CLI and the panel):
//   none    clamp to [0, 1]: highlights above 1 clip, as the tracer's bytes.
//   filmic  Krzysztof Narkowicz's fit of the ACES reference rendering
//           transform ("ACES Filmic Tone Mapping Curve", 2016):
//           x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), clamped: a toe
//           and a shoulder that roll highlights off instead of clipping them.
#include <array>
#include <cstdint>
#include <span>

#include "tracer/base/name_table.h"
#include "tracer/image/display_encoding.h"
#include "tracer/image/float_image.h"
#include "tracer/image/image.h"

namespace tracer {

enum class ToneCurve { none, filmic };
std::span<const NamedValue<ToneCurve>> tone_curves();

inline constexpr float kDisplayGamma = 2.2f;       // encode_channel's gamma
inline constexpr float kMaxExposureStops = 20.0f;  // +-: a million times brighter or darker
inline constexpr float kMinGamma = 0.2f, kMaxGamma = 5.0f;

struct ToneMapping {
  float exposure_stops = 0.0f;  // [-20, 20]; +1 doubles the linear radiance
  ToneCurve curve = ToneCurve::none;
  float gamma = kDisplayGamma;  // [0.2, 5]: the encoding is v^(1/gamma)

  // encode_channel's own settings: the tracer's bytes as traced.
  bool is_default() const {
    return exposure_stops == 0.0f && curve == ToneCurve::none && gamma == kDisplayGamma;
  }
  bool operator==(const ToneMapping&) const = default;
};

// The formula, per channel: clamp(curve(linear * 2^stops))^(1/gamma) * 255
// + 0.5, truncated; NaN and negatives are black.
uint8_t tone_map_by_formula(float linear, const ToneMapping& settings);

// The formula as a table: 255 thresholds over the floats, found once by
// binary search (every step of the formula is monotonic), so a channel costs
// eight compares instead of a pow.
class ToneMapper {
 public:
  explicit ToneMapper(const ToneMapping& settings);
  uint8_t operator()(float linear) const {
    if (default_) return encode_channel(linear);
    const float c = linear > 0.0f ? linear : 0.0f;  // NaN too
    unsigned k = 0;
    for (unsigned step = 128; step > 0; step >>= 1)
      if (c >= thresholds_[k + step]) k += step;
    return uint8_t(k);
  }
  const ToneMapping& settings() const { return settings_; }

 private:
  ToneMapping settings_;
  bool default_ = true;
  std::array<float, 256> thresholds_{};  // [k]: the least linear value shown as k or more
};

// A frame's bytes (alpha 255). With default settings exactly what the
// Renderer stores for the same linear image.
Image tone_map(const FloatImage& linear, const ToneMapping& settings);
// Rows y0 <= y < y1 of linear into out (already linear's size).
void tone_map_rows(const FloatImage& linear, const ToneMapper& mapper, int y0, int y1, Image& out);

// For images that exist only as the tracer's bytes (rows of a frame still
// rendering, a kept frame of the A/B comparison): each byte read back as the
// linear value at its centre (byte / 255)^2.2, then mapped. With default
// settings the bytes are unchanged.
std::array<uint8_t, 256> tone_map_table_for_bytes(const ToneMapping& settings);

}  // namespace tracer
