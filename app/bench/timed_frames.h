#pragma once
// Frame configurations timed round-robin. Each keeps its renderer (its tree
// built, its caches warm), and round r renders every configuration once: on
// a shared machine a burst of load then hits every configuration alike
// instead of the one that happened to run during it.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "tracer/render/render_settings.h"
#include "tracer/render/renderer.h"

namespace tracelab {

struct TimedFrame {
  std::string label;  // what the progress line on stderr calls it
  tracer::RenderSettings settings;
  std::unique_ptr<tracer::Renderer> renderer;
  std::vector<double> render_ms;  // one per timed run
  std::vector<double> cpu_ms;     // the same runs' render threads' CPU time
  double spent_ms = 0.0;          // wall time of the timed runs
};

// k rounds. After the first, a configuration whose runs took budget_seconds
// in all sits the rest out (every configuration runs at least once).
void time_round_robin(std::vector<TimedFrame>& frames, int k,
                      double budget_seconds = std::numeric_limits<double>::infinity());

}  // namespace tracelab
