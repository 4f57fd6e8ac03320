#pragma once
// oneTBB's work-stealing parallel_for over the tiles of tile_scheduler.h (the
// same grid), in a task_arena of N threads: the production-grade reference
// for the hand-made pools (Intel oneTBB, "parallel_for" and "task_arena" in
// the oneAPI specification). Built only when CMake finds TBB
// (TRACELAB_HAS_TBB).
#include <memory>

#include "tracer/schedule/scheduler.h"
#include "tracer/schedule/tile_scheduler.h"

namespace tracer {

class TbbScheduler final : public Scheduler {
 public:
  explicit TbbScheduler(int threads, const TileSettings& settings = {});
  ~TbbScheduler() override;
  void run(int width, int height, const RectJob& job) override;
  int threads() const override { return threads_; }

 private:
  struct Arena;  // tbb::task_arena, kept out of this header
  int threads_;
  TileSettings settings_;
  std::unique_ptr<Arena> arena_;
};

}  // namespace tracer
