#pragma once
// `tracelab bench --accuracy`: speed against accuracy on one view. One row per
// configuration (the stages, threads and BVH depths, which must all give the
// same image, and the knobs that trade accuracy for speed: samples per pixel,
// light samples, bounces, ray offsets), each with its frame time (k-best),
// Mrays/s and its error against the view's reference (reference_images.h).
// scripts/accuracy_chart.py draws the CSV as a log-log chart with its Pareto
// front.
#include <string>

#include "tracer/render/render_settings.h"

namespace tracelab {

struct AccuracyBenchOptions {
  int k = 3;                   // timed runs per configuration
  double budget_seconds = 20;  // per configuration, after the first run
  std::string csv_path;
};

// scene_path: an OBJ file, or empty for the bundled default scene.
int run_accuracy_bench(const std::string& scene_path, const tracer::RenderSettings& base,
                       const AccuracyBenchOptions& bench);

}  // namespace tracelab
