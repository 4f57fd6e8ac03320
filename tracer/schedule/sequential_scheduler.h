#pragma once
// Stage 1: the calling thread renders the rows in order.
#include "tracer/schedule/scheduler.h"

namespace tracer {

class SequentialScheduler final : public Scheduler {
 public:
  void run(int width, int height, const RectJob& job) override;
  int threads() const override { return 1; }
};

}  // namespace tracer
