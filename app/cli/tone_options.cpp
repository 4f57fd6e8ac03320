#include "app/cli/tone_options.h"

#include <cmath>
#include <cstdlib>

#include "tracer/base/error.h"
#include "tracer/base/name_table.h"

namespace tracelab {
namespace {

std::string number(float value) {
  std::string text = std::to_string(value);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text;
}

// text as a float in [lo, hi]; one line naming the flag otherwise.
float parse_in_range(const std::string& text, const char* flag, const char* what, float lo,
                     float hi) {
  char* end = nullptr;
  const float value = std::strtof(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value) || value < lo ||
      value > hi)
    throw tracer::InputError(std::string(flag) + " '" + text + "': expected " + what + " from " +
                             number(lo) + " to " + number(hi));
  return value;
}

}  // namespace

void add_tone_options(CLI::App& command, ToneOptions& o) {
  command
      .add_option("--exposure", o.exposure,
                  "PNG: scale the linear radiance by 2^stops before the curve (the viewer's "
                  "exposure)")
      ->default_str("0");
  std::string curves = "PNG: tone curve:";
  for (const auto& row : tracer::tone_curves())
    curves += std::string(&row == tracer::tone_curves().data() ? " " : "; ") + row.name + " (" +
              row.summary + ")";
  command.add_option("--tonemap", o.tonemap, curves)->default_str("none");
  command.add_option("--gamma", o.gamma, "PNG: display gamma, the encoding is v^(1/gamma)")
      ->default_str("2.2");
}

tracer::ToneMapping resolve_tone(const ToneOptions& o) {
  tracer::ToneMapping tone;
  if (!o.exposure.empty())
    tone.exposure_stops = parse_in_range(o.exposure, "--exposure", "stops",
                                         -tracer::kMaxExposureStops, tracer::kMaxExposureStops);
  if (!o.tonemap.empty()) {
    const auto* row = tracer::find_by_name(tracer::tone_curves(), o.tonemap);
    if (!row)
      throw tracer::InputError("--tonemap '" + o.tonemap + "': unknown tone curve (known: " +
                               tracer::joined_names(tracer::tone_curves()) + ")");
    tone.curve = row->value;
  }
  if (!o.gamma.empty())
    tone.gamma =
        parse_in_range(o.gamma, "--gamma", "a gamma", tracer::kMinGamma, tracer::kMaxGamma);
  return tone;
}

}  // namespace tracelab
