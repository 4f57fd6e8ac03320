#pragma once
// `tracelab bench --tables ladder`: the report's Table 3.1 and beyond. Every
// stage renders the same frame; its image must equal the reference stage's
// (sequential unless told otherwise) before its time is printed, and the
// timed runs go round-robin over the stages, k-best of each.
#include <memory>
#include <ostream>
#include <vector>

#include "tracer/render/render_settings.h"
#include "tracer/render/stage_table.h"
#include "tracer/scene/scene.h"

namespace tracelab {

struct LadderBenchOptions {
  int k = 8;                      // timed runs per stage: the report's k
  double budget_seconds = 120.0;  // per stage: no further runs start after this long
  std::vector<const tracer::StagePreset*> stages;  // in the order given
  const tracer::StagePreset* reference = nullptr;  // an exact stage: whose image all must equal
};

// Prints the table on stdout and appends CSV rows to csv. False when an
// exact stage's image differs from the reference's.
bool run_ladder_table(std::shared_ptr<const tracer::Scene> scene,
                      const tracer::RenderSettings& base, const LadderBenchOptions& options,
                      std::ostream& csv);

}  // namespace tracelab
