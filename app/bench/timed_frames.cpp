#include "app/bench/timed_frames.h"

#include <cstdio>

#include "app/bench/bench_clock.h"

namespace tracelab {

void time_round_robin(std::vector<TimedFrame>& frames, int k, double budget_seconds) {
  for (int round = 0; round < k; ++round)
    for (TimedFrame& frame : frames) {
      if (round > 0 && frame.spent_ms > budget_seconds * 1e3) continue;
      std::fprintf(stderr, "\rbench: round %d/%d, %-24s", round + 1, k, frame.label.c_str());
      std::fflush(stderr);
      tracer::Image image;
      const double start = now_ms();
      const tracer::FrameStats stats = frame.renderer->render(frame.settings, image);
      frame.render_ms.push_back(stats.render_ms);
      frame.cpu_ms.push_back(stats.cpu_ms);
      frame.spent_ms += now_ms() - start;
    }
  std::fprintf(stderr, "\n");
}

}  // namespace tracelab
