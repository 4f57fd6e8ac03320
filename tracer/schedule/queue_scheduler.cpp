#include "tracer/schedule/queue_scheduler.h"

#include <algorithm>

namespace tracer {

void QueueScheduler::run(int width, int height, const RectJob& job) {
  // About 16 row ranges per worker: small enough that no worker is left with
  // the slow rows at the end, large enough that the lock is rarely contended.
  const int rows_per_job = std::max(1, height / (16 * pool_.size()));
  for (int y = 0; y < height; y += rows_per_job) {
    const PixelRect rect{0, y, width, std::min(height, y + rows_per_job)};
    pool_.submit([&job, rect] { job(rect); });
  }
  pool_.wait();
}

}  // namespace tracer
