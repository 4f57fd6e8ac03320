#include "tracer/schedule/row_thread_scheduler.h"

#include <exception>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "tracer/base/error.h"

namespace tracer {

void RowThreadScheduler::run(int width, int height, const RectJob& job) {
  std::vector<std::thread> threads;
  threads.reserve(size_t(height));
  std::mutex error_mutex;
  std::exception_ptr first_error;
  std::string refused;
  for (int y = 0; y < height; ++y) {
    try {
      threads.emplace_back([&, y] {
        try {
          job({0, y, width, y + 1});
        } catch (...) {
          std::lock_guard lock(error_mutex);
          if (!first_error) first_error = std::current_exception();
        }
      });
    } catch (const std::system_error& e) {
      // Too many threads for this system: stop starting more, finish the rest.
      refused = "row-threads: the system refused to start thread " + std::to_string(y + 1) +
                " of " + std::to_string(height) + " (" + e.what() +
                "); the frame is incomplete. Use a stage with a thread pool, e.g. --stage queue";
      break;
    }
  }
  for (std::thread& t : threads) t.join();
  if (!refused.empty()) throw RenderError(refused);
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace tracer
