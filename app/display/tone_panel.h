#pragma once
// The panel's tone controls: exposure, tone curve and gamma, the same
// settings as `render --exposure --tonemap --gamma` (tracer/image/tone_mapping.h),
// and a button back to the bytes as traced.
#include "tracer/image/tone_mapping.h"

namespace tracelab::display {

void tone_controls(tracer::ToneMapping& tone);

}  // namespace tracelab::display
