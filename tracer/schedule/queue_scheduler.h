#pragma once
// Stages 3-5: the frame cut into row ranges, queued on a persistent ThreadPool.
#include "tracer/schedule/scheduler.h"
#include "tracer/schedule/thread_pool.h"

namespace tracer {

class QueueScheduler final : public Scheduler {
 public:
  explicit QueueScheduler(int threads) : pool_(threads) {}
  void run(int width, int height, const RectJob& job) override;
  int threads() const override { return pool_.size(); }

 private:
  ThreadPool pool_;
};

}  // namespace tracer
