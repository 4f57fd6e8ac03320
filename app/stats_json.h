#pragma once
// The --stats JSON of one rendered frame.
#include <string>

#include "tracer/render_settings.h"
#include "tracer/renderer.h"

namespace tracelab {

std::string frame_stats_json(const tracer::Scene& scene, const tracer::RenderSettings& settings,
                             const tracer::FrameStats& frame, double build_ms);
void write_text_file(const std::string& path, const std::string& text);

}  // namespace tracelab
