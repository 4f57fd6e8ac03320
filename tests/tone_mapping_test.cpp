// Tone mapping (tracer/image/tone_mapping.h): the defaults are exactly the
// tracer's encoding, the table gives the formula's byte, exposure is a
// power of two on the radiance, filmic rolls highlights off, and bad values
// stay black.
#include "tracer/image/tone_mapping.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "tracer/image/display_encoding.h"

namespace tracer {
namespace {

// Floats from 0 to +inf and a few below, every `stride`th bit pattern.
template <class F>
void for_sampled_floats(uint32_t stride, F&& f) {
  const uint32_t top = std::bit_cast<uint32_t>(std::numeric_limits<float>::infinity());
  for (uint64_t bits = 0; bits <= top; bits += stride) f(std::bit_cast<float>(uint32_t(bits)));
  for (float v : {-0.0f, -1.0f, -std::numeric_limits<float>::infinity(),
                  std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::max()})
    f(v);
}

TEST(ToneMapping, DefaultsAreTheTracersEncoding) {
  const ToneMapping defaults;
  ASSERT_TRUE(defaults.is_default());
  const ToneMapper mapper(defaults);
  for_sampled_floats(997, [&](float v) {
    ASSERT_EQ(mapper(v), encode_channel(v)) << v;
    ASSERT_EQ(tone_map_by_formula(v, defaults), encode_channel_by_pow(v)) << v;
  });
  const auto table = tone_map_table_for_bytes(defaults);
  for (int b = 0; b < 256; ++b) EXPECT_EQ(table[size_t(b)], b);
}

TEST(ToneMapping, TableGivesTheFormulasByte) {
  for (const ToneMapping& s :
       {ToneMapping{1.5f, ToneCurve::none, 2.2f}, ToneMapping{-3.0f, ToneCurve::filmic, 2.2f},
        ToneMapping{0.0f, ToneCurve::filmic, 1.0f}, ToneMapping{20.0f, ToneCurve::filmic, 5.0f},
        ToneMapping{-20.0f, ToneCurve::none, 0.2f}}) {
    const ToneMapper mapper(s);
    long differing = 0;
    for_sampled_floats(4099, [&](float v) { differing += mapper(v) != tone_map_by_formula(v, s); });
    EXPECT_EQ(differing, 0) << s.exposure_stops << " stops, gamma " << s.gamma;
  }
}

TEST(ToneMapping, ExposureScalesTheRadianceByPowersOfTwo) {
  const ToneMapper plus_one({1.0f, ToneCurve::none, kDisplayGamma});
  const ToneMapper minus_two({-2.0f, ToneCurve::none, kDisplayGamma});
  for (float v = 0.0f; v < 2.0f; v += 0.00123f) {
    EXPECT_EQ(plus_one(v), encode_channel(v * 2.0f)) << v;
    EXPECT_EQ(minus_two(v), encode_channel(v * 0.25f)) << v;
  }
}

TEST(ToneMapping, FilmicRollsHighlightsOffWhereNoneClips) {
  const ToneMapper none({0.0f, ToneCurve::none, kDisplayGamma});
  const ToneMapper filmic({0.0f, ToneCurve::filmic, kDisplayGamma});
  EXPECT_EQ(none(1.0f), 255);
  EXPECT_EQ(none(4.0f), 255);
  EXPECT_LT(filmic(1.0f), filmic(2.0f));
  EXPECT_LT(filmic(2.0f), filmic(4.0f));
  EXPECT_LT(filmic(4.0f), 255);
  EXPECT_EQ(filmic(1e30f), 255);
  EXPECT_EQ(filmic(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(filmic(0.0f), 0);
}

TEST(ToneMapping, GammaOneIsLinear) {
  const ToneMapper linear({0.0f, ToneCurve::none, 1.0f});
  EXPECT_EQ(linear(0.5f), 128);
  EXPECT_EQ(linear(0.25f), 64);
}

TEST(ToneMapping, NanAndNegativesAreBlack) {
  for (const ToneMapping& s : {ToneMapping{}, ToneMapping{3.0f, ToneCurve::filmic, 1.8f}}) {
    const ToneMapper mapper(s);
    EXPECT_EQ(mapper(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(mapper(-1.0f), 0);
    EXPECT_EQ(mapper(-std::numeric_limits<float>::infinity()), 0);
  }
}

TEST(ToneMapping, AnImageWithDefaultsHasTheRenderersBytes) {
  FloatImage linear(4, 2);
  for (size_t i = 0; i < linear.rgb.size(); ++i)
    linear.rgb[i] = glm::vec3(float(i) * 0.2f, -1.0f, std::numeric_limits<float>::quiet_NaN());
  const Image bytes = tone_map(linear, ToneMapping{});
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(bytes.pixel(x, y)[c], encode_channel(linear.at(x, y)[c]));
      EXPECT_EQ(bytes.pixel(x, y)[3], 255);
    }
}

}  // namespace
}  // namespace tracer
