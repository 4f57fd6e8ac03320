#include "tracer/sequential_scheduler.h"

#include <thread>

namespace tracer {

int hardware_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : int(n);
}

void SequentialScheduler::run(int width, int height, const RectJob& job) {
  for (int y = 0; y < height; ++y) job({0, y, width, y + 1});
}

}  // namespace tracer
