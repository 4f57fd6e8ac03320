#pragma once
// How the frame is shown (never how it is traced): its tone mapping
// (exposure, curve, gamma: tracer/image/tone_mapping.h, mapped on the CPU by
// toned_frame.h, the same bytes `render` writes with the same flags) and the
// heat map. The shader in shaders/image.frag shows the mapped bytes as they are.
#include "app/display/frame_texture.h"
#include "tracer/image/tone_mapping.h"

namespace tracelab::display {

struct DisplaySettings {
  tracer::ToneMapping tone;  // the default: the bytes as traced
  bool heat_map = false;     // show traversal cost instead of colour
  CostChannel heat_channel = CostChannel::triangles;
};

}  // namespace tracelab::display
