#pragma once
// `tracelab bench --accuracy`: speed against accuracy on one view. One row per
// configuration (the stages, threads and BVH depths, which must all give the
// same image, and the knobs that trade accuracy for speed: samples per pixel,
// light samples, bounces, ray offsets), each with its frame time (k-best,
// wall and CPU), Mrays/s and its error against the view's reference in its
// own light model (reference_images.h): point-lit rows against the
// point-light reference, area-lit rows against the area-light one.
// scripts/accuracy_chart.py draws the CSV as a log-log chart with its Pareto
// front.
#include <memory>
#include <string>
#include <vector>

#include "app/io/k_best.h"
#include "tracer/image/image_error.h"
#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracelab {

struct AccuracyBenchOptions {
  int k = 3;                   // timed runs per configuration
  double budget_seconds = 20;  // per configuration, after the first run
  std::string csv_path;
};

struct AccuracyRow {
  std::string sweep;  // "stages", "threads", "depth", "samples", "bounces", "offsets", "triangles"
  std::string label;  // what the chart prints next to the point
  tracer::RenderSettings settings;
  int threads = 1;                // FrameStats::threads
  KBest wall;                     // render ms
  KBest cpu;                      // the render threads' CPU ms
  double mrays_per_second = 0.0;  // at the best wall time
  tracer::ImageError error;       // against the reference of its light model
  int reference_light_samples = 0;
};

// Every configuration of the sweep on one view of the scene loaded from
// scene_file, measured (progress on stderr).
std::vector<AccuracyRow> measure_accuracy(const std::string& scene_file,
                                          std::shared_ptr<const tracer::Scene> scene,
                                          const tracer::RenderSettings& base,
                                          const AccuracyBenchOptions& bench);

// scene_path: an OBJ file, or empty for the bundled default scene.
// measure_accuracy, printed as a table (and written as CSV when asked).
int run_accuracy_bench(const std::string& scene_path, const tracer::RenderSettings& base,
                       const AccuracyBenchOptions& bench);

}  // namespace tracelab
