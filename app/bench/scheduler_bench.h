#pragma once
// `tracelab bench --tables schedulers`: the pooled schedulers side by side on
// one acceleration structure, at 1 thread and at the bench's thread count,
// timed round-robin like the ladder. Every run must give the first one's image.
#include <memory>
#include <ostream>
#include <string>

#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracelab {

struct SchedulerBenchOptions {
  int k = 8;                   // timed runs per (scheduler, threads)
  std::string accel = "wide";  // the structure every scheduler runs on
};

// Prints the table on stdout and appends CSV rows to csv. False when a
// scheduler or thread count changed the image.
bool run_scheduler_table(std::shared_ptr<const tracer::Scene> scene,
                         const tracer::RenderSettings& base, const SchedulerBenchOptions& options,
                         std::ostream& csv);

}  // namespace tracelab
