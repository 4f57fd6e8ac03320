#pragma once
// `tracelab bench --tables growth`: issue 5's growth targets. The bench's
// scene alone (CornellBox-Water: 7,088 triangles) and with a generated sphere
// of about a million triangles inside its box (tracer/generated_sphere.h). For
// sah, wide and embree (when built): triangles, build ms (sequential and
// parallel), bytes per triangle, primary-ray ms on the bench's camera (packets
// where the structure has them) and the growth ratio big / small, each beside
// the target. Timed round-robin, k-best, like the ladder; the hits of
// every exact structure must equal sah's bit for bit before a time is printed.
#include <cstddef>
#include <memory>
#include <ostream>

#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracelab {

struct GrowthBenchOptions {
  int k = 8;                          // timed runs of each build and each ray set
  double budget_seconds = 120.0;      // per row: no further runs start after this long
  size_t sphere_triangles = 1000000;  // about: the sphere's rings round it
};

// Prints the table on stdout and appends its CSV rows (the bench's columns)
// to csv. False when a check failed: a parallel tree is not the sequential
// one, or an exact structure's hits are not sah's.
bool run_growth_table(std::shared_ptr<const tracer::Scene> scene,
                      const tracer::RenderSettings& settings, const GrowthBenchOptions& options,
                      std::ostream& csv);

}  // namespace tracelab
