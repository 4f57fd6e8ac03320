#include "tracer/schedule/sequential_scheduler.h"

#include <exception>
#include <thread>

namespace tracer {

int hardware_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : int(n);
}

void SequentialScheduler::run(int width, int height, const RectJob& job) {
  // Same contract as the threaded schedulers: every row runs, then the first
  // exception is rethrown.
  std::exception_ptr first_error;
  for (int y = 0; y < height; ++y) {
    try {
      job({0, y, width, y + 1});
    } catch (...) {
      if (!first_error) first_error = std::current_exception();
    }
  }
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace tracer
