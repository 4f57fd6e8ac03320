#include "tracer/image/tone_mapping.h"

#include <bit>
#include <cmath>
#include <limits>

namespace tracer {

std::span<const NamedValue<ToneCurve>> tone_curves() {
  static constexpr NamedValue<ToneCurve> kRows[] = {
      {ToneCurve::none, "none", "clamp to [0, 1], as the tracer encodes"},
      {ToneCurve::filmic, "filmic", "ACES fit (Narkowicz): highlights roll off, not clip"},
  };
  return kRows;
}

namespace {

float curve_of(float x, ToneCurve curve) {
  if (curve == ToneCurve::filmic) x = (x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f);
  return x;
}

}  // namespace

uint8_t tone_map_by_formula(float linear, const ToneMapping& s) {
  if (!(linear > 0.0f)) return 0;  // NaN and negatives
  const float exposed = linear * std::exp2(s.exposure_stops);
  // Capped where the curve is 1 long since, so that its x^2 stays finite.
  const float curved = curve_of(std::fmin(exposed, 1e18f), s.curve);
  const float c = std::fmin(std::fmax(curved, 0.0f), 1.0f);
  return uint8_t(std::pow(c, 1.0f / s.gamma) * 255.0f + 0.5f);
}

ToneMapper::ToneMapper(const ToneMapping& settings)
    : settings_(settings), default_(settings.is_default()) {
  if (default_) return;
  // Non-negative floats are ordered as their bit patterns, up to +inf.
  const uint32_t top = std::bit_cast<uint32_t>(std::numeric_limits<float>::infinity());
  thresholds_[0] = 0.0f;
  for (unsigned k = 1; k < 256; ++k) {
    uint32_t lo = 0, hi = top;  // the least pattern with a byte >= k is in [lo, hi]
    while (lo < hi) {
      const uint32_t mid = lo + (hi - lo) / 2;
      if (tone_map_by_formula(std::bit_cast<float>(mid), settings) >= k)
        hi = mid;
      else
        lo = mid + 1;
    }
    thresholds_[k] = std::bit_cast<float>(lo);  // +inf: no float reaches k
  }
}

void tone_map_rows(const FloatImage& linear, const ToneMapper& mapper, int y0, int y1, Image& out) {
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < linear.width; ++x) {
      uint8_t* p = out.pixel(x, y);
      const glm::vec3& c = linear.at(x, y);
      p[0] = mapper(c.r);
      p[1] = mapper(c.g);
      p[2] = mapper(c.b);
      p[3] = 255;
    }
}

Image tone_map(const FloatImage& linear, const ToneMapping& settings) {
  Image out(linear.width, linear.height);
  tone_map_rows(linear, ToneMapper(settings), 0, linear.height, out);
  return out;
}

std::array<uint8_t, 256> tone_map_table_for_bytes(const ToneMapping& settings) {
  std::array<uint8_t, 256> table{};
  const ToneMapper mapper(settings);
  for (int b = 0; b < 256; ++b)
    table[size_t(b)] =
        settings.is_default() ? uint8_t(b) : mapper(std::pow(float(b) / 255.0f, kDisplayGamma));
  return table;
}

}  // namespace tracer
