#pragma once
// --exposure, --tonemap and --gamma: how `render` (and `view`) turn linear
// radiance into the PNG's bytes (tracer/image/tone_mapping.h). Kept as text
// until resolved so that a bad value gets one line naming its flag.
#include <CLI/CLI.hpp>
#include <string>

#include "tracer/image/tone_mapping.h"

namespace tracelab {

struct ToneOptions {
  std::string exposure;  // stops; empty: 0
  std::string tonemap;   // a name of tracer::tone_curves(); empty: none
  std::string gamma;     // empty: 2.2
};

void add_tone_options(CLI::App& command, ToneOptions& options);
// Throws tracer::InputError naming the flag.
tracer::ToneMapping resolve_tone(const ToneOptions& options);

}  // namespace tracelab
