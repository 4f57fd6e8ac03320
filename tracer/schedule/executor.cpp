#include "tracer/schedule/executor.h"

#include <condition_variable>
#include <deque>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "tracer/schedule/scheduler.h"

namespace tracer {

// The workers and one queue of loops waiting for helpers, under one mutex:
// a build queues a few dozen loops in all, so the lock is never contended
// enough to pay for anything cleverer (the chunks themselves are claimed
// without it).
class ParallelExecutor::Pool {
 public:
  explicit Pool(int workers) {
    workers_.reserve(size_t(workers));
    for (int i = 0; i < workers; ++i) {
      try {
        workers_.emplace_back([this] { work(); });
      } catch (const std::system_error&) {
        break;  // fewer workers; the caller still runs every chunk
      }
    }
  }

  ~Pool() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    for (std::thread& t : workers_) t.join();
  }

  size_t workers() const { return workers_.size(); }

  void run(size_t chunks, executor_detail::ChunkRef chunk) {
    Loop loop{chunk, chunks};
    // One queue entry per worker that could help, no more than there are
    // chunks the caller would not take first.
    const size_t helpers = std::min(workers_.size(), chunks - 1);
    {
      const std::lock_guard lock(mutex_);
      queue_.insert(queue_.end(), helpers, &loop);
      loop.entries = helpers;
    }
    changed_.notify_all();
    loop.claim();
    std::unique_lock lock(mutex_);
    // Entries no one took would find no chunk left: drop them.
    const auto untaken = std::remove(queue_.begin(), queue_.end(), &loop);
    loop.entries -= size_t(queue_.end() - untaken);
    queue_.erase(untaken, queue_.end());
    // Wait for the helpers still claiming, running other loops' chunks
    // meanwhile: the newest loops first, the most deeply nested, likely the
    // ones this loop's helpers are waiting for.
    while (loop.entries > 0) {
      if (queue_.empty()) {
        changed_.wait(lock);
        continue;
      }
      Loop* other = queue_.back();
      queue_.pop_back();
      help(*other, lock);
    }
    // The mutex orders the helpers' writes before the caller's return.
  }

 private:
  struct Loop {
    executor_detail::ChunkRef chunk;
    size_t chunks;
    std::atomic<size_t> next{0};
    size_t entries = 0;  // queued or claiming, under the pool's mutex

    void claim() {
      for (size_t c = next.fetch_add(1, std::memory_order_relaxed); c < chunks;
           c = next.fetch_add(1, std::memory_order_relaxed))
        chunk(c);
    }
  };

  void help(Loop& loop, std::unique_lock<std::mutex>& lock) {
    lock.unlock();
    loop.claim();
    lock.lock();
    // Under the lock: the loop's owner cannot return (and free it) before.
    // All, since waiting owners and idle workers share the condition.
    if (--loop.entries == 0) changed_.notify_all();
  }

  // Workers take the oldest loop: the outermost, the biggest piece of work.
  void work() {
    std::unique_lock lock(mutex_);
    for (;;) {
      changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping; every loop has been joined
      Loop* loop = queue_.front();
      queue_.pop_front();
      help(*loop, lock);
    }
  }

  std::vector<std::thread> workers_;
  std::deque<Loop*> queue_;  // one entry per helper a loop asks for
  std::mutex mutex_;
  std::condition_variable changed_;  // an entry queued, a loop's helpers done, or stopping
  bool stopping_ = false;
};

ParallelExecutor::ParallelExecutor(int threads) {
  if (threads < 1) throw std::invalid_argument("ParallelExecutor: needs at least one thread");
  pool_ = std::make_unique<Pool>(threads - 1);
}

ParallelExecutor::~ParallelExecutor() = default;

int ParallelExecutor::threads() const { return int(pool_->workers()) + 1; }

void ParallelExecutor::run_chunks(size_t chunks, executor_detail::ChunkRef chunk) const {
  if (chunks == 1 || pool_->workers() == 0) {  // nothing to share: no lock, no queue
    for (size_t c = 0; c < chunks; ++c) chunk(c);
    return;
  }
  pool_->run(chunks, chunk);
}

const ParallelExecutor& shared_parallel_executor() {
  static const ParallelExecutor executor(hardware_threads());
  return executor;
}

}  // namespace tracer
