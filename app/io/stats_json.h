#pragma once
// The --stats JSON of one rendered frame.
#include <string>

#include "tracer/image/image_error.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/renderer.h"

namespace tracelab {

// error: the frame's error against its view's reference, when measured.
std::string frame_stats_json(const tracer::Scene& scene, const tracer::RenderSettings& settings,
                             const tracer::FrameStats& frame, double build_ms,
                             const tracer::ImageError* error = nullptr);
// Atomically (atomic_file.h); `what` names the content in messages ("stats JSON").
void write_text_file(const std::string& path, const std::string& text, const char* what);
// text as a JSON string: quoted, with quotes, backslashes and control characters escaped.
std::string json_quoted(const std::string& text);
// {"rmse": ..., "psnr_db": ..., ...}: one object, for stats and compare.
std::string image_error_json(const tracer::ImageError& error);

}  // namespace tracelab
