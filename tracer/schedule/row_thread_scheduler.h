#pragma once
// Stage 2, as the report did it: one std::thread per image row (768 threads
// at 1024x768), all started, then all joined. The OS does the scheduling.
#include "tracer/schedule/scheduler.h"

namespace tracer {

class RowThreadScheduler final : public Scheduler {
 public:
  void run(int width, int height, const RectJob& job) override;
  int threads() const override { return 0; }  // one per row
};

}  // namespace tracer
