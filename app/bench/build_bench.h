#pragma once
// `tracelab bench --tables build`: the report's Table 3.2 for every tree.
// Each structure that builds one is built k times sequentially and in
// parallel; every parallel tree must equal the sequential one.
#include <ostream>

#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracelab {

struct BuildBenchOptions {
  int k = 8;                      // builds per (structure, mode)
  double budget_seconds = 120.0;  // per (structure, mode): no further builds after this long
};

// Prints the table on stdout and appends CSV rows to csv. False when a
// parallel build gave another tree than the sequential one.
bool run_build_table(const tracer::Scene& scene, const tracer::RenderSettings& base,
                     const BuildBenchOptions& options, std::ostream& csv);

}  // namespace tracelab
