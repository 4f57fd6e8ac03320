// The persistent queue pool (thread_pool.h). In tracelab_thread_tests, which
// CI runs under ThreadSanitizer.
#include "tracer/schedule/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace tracer {
namespace {

TEST(ThreadPool, RunsEveryJobExactlyOnce) {
  for (int threads : {1, 2, 3, 8}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    std::vector<std::atomic<int>> runs(2000);
    for (std::atomic<int>& r : runs) pool.submit([&r] { r.fetch_add(1); });
    pool.wait();
    for (size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i].load(), 1) << "job " << i;
  }
}

TEST(ThreadPool, WaitRethrowsAJobsException) {
  ThreadPool pool(3);
  std::atomic<int> finished{0};
  for (int i = 0; i < 100; ++i)
    pool.submit([i, &finished] {
      if (i == 37) throw std::runtime_error("job 37 failed");
      finished.fetch_add(1);
    });
  try {
    pool.wait();
    ADD_FAILURE() << "wait() did not rethrow";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 37 failed");
  }
  EXPECT_EQ(finished.load(), 99) << "the other jobs still run";
  // The error is reported once; the pool keeps working.
  pool.submit([&finished] { finished.fetch_add(1); });
  EXPECT_NO_THROW(pool.wait());
  EXPECT_EQ(finished.load(), 100);
}

TEST(ThreadPool, ReusedAcrossManyWaits) {
  ThreadPool pool(4);
  std::atomic<long> sum{0};
  for (int round = 0; round < 300; ++round) {
    for (int i = 0; i < 10; ++i) pool.submit([&sum, i] { sum.fetch_add(i); });
    pool.wait();
    ASSERT_EQ(sum.load(), 45L * (round + 1)) << "round " << round;
  }
}

TEST(ThreadPool, WaitWithoutJobsReturns) {
  ThreadPool pool(2);
  pool.wait();
  pool.wait();
  SUCCEED();
}

TEST(ThreadPool, DestroyedWithoutJobs) {
  for (int round = 0; round < 20; ++round) {
    ThreadPool pool(1 + round % 8);
  }
  SUCCEED();
}

TEST(ThreadPool, DestructionFinishesQueuedJobs) {
  std::atomic<int> runs{0};
  {
    ThreadPool pool(2);
    for (int i = 0; i < 500; ++i) pool.submit([&runs] { runs.fetch_add(1); });
  }
  EXPECT_EQ(runs.load(), 500);
}

}  // namespace
}  // namespace tracer
