#pragma once
// The report's "queue pool": N persistent workers pulling jobs from one queue
// guarded by a std::mutex and a condition variable. It lives as long as its
// owner, so the threads are made once and reused frame after frame.
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tracer {

class ThreadPool {
 public:
  // Throws RenderError when the system refuses to start a worker.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return int(workers_.size()); }
  void submit(std::function<void()> job);
  // Blocks until every submitted job has finished; rethrows the first
  // exception a job threw since the last wait.
  void wait();

 private:
  void work();
  void stop_workers();  // lets queued jobs finish, then joins every worker

  std::vector<std::thread> workers_;
  std::deque<std::function<void()>> queue_;
  std::mutex mutex_;
  std::condition_variable job_ready_;
  std::condition_variable all_done_;
  int running_ = 0;
  bool stopping_ = false;
  std::exception_ptr first_error_;
};

}  // namespace tracer
