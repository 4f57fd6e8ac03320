#pragma once
// Square tiles claimed from one atomic counter, no lock (as pbrt-v4 does it:
// one long-lived pool, about 8 tiles per thread, the calling thread works
// too). N threads are N - 1 persistent pool workers plus the caller.
#include <memory>

#include "tracer/schedule/scheduler.h"
#include "tracer/schedule/thread_pool.h"

namespace tracer {

struct TileGrid {
  int edge = 1;  // pixels; the last column and row of tiles may be narrower
  int columns = 0;
  int rows = 0;
  int count() const { return columns * rows; }
  PixelRect tile(int index, int width, int height) const;
};

struct TileSettings {
  int tiles_per_thread = 8;  // enough that no thread waits long at the end of a frame
  int max_edge = 32;         // pixels: small tiles share the slow regions out
  int min_edge = 4;          // pixels: smaller tiles would cost more in claims than they win
};

// The tiles for a width x height frame on `threads` threads.
TileGrid make_tile_grid(int width, int height, int threads, const TileSettings& settings = {});

class TileScheduler final : public Scheduler {
 public:
  // Throws RenderError when the system refuses to start a worker.
  explicit TileScheduler(int threads, const TileSettings& settings = {});
  void run(int width, int height, const RectJob& job) override;
  int threads() const override { return threads_; }

 private:
  int threads_;
  TileSettings settings_;
  // Only the claim loops go through its queue: threads_ - 1 jobs a frame.
  std::unique_ptr<ThreadPool> pool_;  // null for one thread
};

}  // namespace tracer
