// The sequential and parallel executors (executor.h): the same loops, the
// same results, nested use, exceptions. In tracelab_thread_tests, which CI
// runs under ThreadSanitizer.
#include "tracer/schedule/executor.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/accel/binned_sah_builder.h"
#include "tracer/schedule/scheduler.h"

namespace tracer {
namespace {

// A sequential executor and parallel ones of 1, 2, 3 and 7 threads (more
// than this machine's cores: a chunk may then wait for a descheduled one).
std::vector<std::unique_ptr<Executor>> executors() {
  std::vector<std::unique_ptr<Executor>> out;
  out.push_back(std::make_unique<SequentialExecutor>());
  for (int threads : {1, 2, 3, 7}) out.push_back(std::make_unique<ParallelExecutor>(threads));
  return out;
}

std::string name(const Executor& executor) {
  return dynamic_cast<const SequentialExecutor*>(&executor)
             ? "sequential"
             : "parallel, " + std::to_string(executor.threads()) + " threads";
}

TEST(Executor, ThreadCounts) {
  EXPECT_EQ(SequentialExecutor().threads(), 1);
  for (int threads : {1, 2, 5}) EXPECT_EQ(ParallelExecutor(threads).threads(), threads);
  EXPECT_EQ(shared_parallel_executor().threads(), hardware_threads());
  EXPECT_THROW(ParallelExecutor(0), std::invalid_argument);
}

TEST(Executor, ForEachCoversEveryIndexOnce) {
  for (const auto& executor : executors()) {
    SCOPED_TRACE(name(*executor));
    for (size_t size : {0, 1, 2, 7, 1000}) {
      std::vector<std::atomic<int>> runs(size + 10);
      executor->for_each(5, 5 + size, [&](size_t i) { runs[i].fetch_add(1); });
      for (size_t i = 0; i < runs.size(); ++i)
        ASSERT_EQ(runs[i].load(), i >= 5 && i < 5 + size ? 1 : 0)
            << "index " << i << " of " << size;
    }
  }
}

TEST(Executor, ForEachRangeCutsTheSameChunksOnEveryExecutor) {
  for (const auto& executor : executors()) {
    SCOPED_TRACE(name(*executor));
    for (size_t grain : {0, 1, 3, 64, 5000}) {
      std::mutex lock;
      std::set<std::pair<size_t, size_t>> ranges;
      std::vector<std::atomic<int>> runs(1003);
      executor->for_each_range(3, 1003, grain, [&](size_t first, size_t last) {
        for (size_t i = first; i < last; ++i) runs[i].fetch_add(1);
        const std::lock_guard hold(lock);
        ranges.emplace(first, last);
      });
      // Ranges of `grain` (0 counts as 1) from the start, the last one shorter.
      std::set<std::pair<size_t, size_t>> want;
      const size_t step = std::max<size_t>(grain, 1);
      for (size_t first = 3; first < 1003; first += step)
        want.emplace(first, std::min<size_t>(1003, first + step));
      EXPECT_EQ(ranges, want) << "grain " << grain;
      for (size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i].load(), i >= 3 ? 1 : 0) << i;
    }
  }
}

TEST(Executor, SequentialRunsInOrderOnTheCallingThread) {
  const SequentialExecutor executor;
  std::vector<size_t> order;
  const std::thread::id caller = std::this_thread::get_id();
  executor.for_each(0, 50, [&](size_t i) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    order.push_back(i);
  });
  for (size_t i = 0; i < order.size(); ++i) ASSERT_EQ(order[i], i);
  EXPECT_EQ(order.size(), 50u);
}

TEST(Executor, OneThreadIsTheCallingThread) {
  const ParallelExecutor executor(1);
  const std::thread::id caller = std::this_thread::get_id();
  executor.for_each(0, 100, [&](size_t) { EXPECT_EQ(std::this_thread::get_id(), caller); });
}

// Float sums are not associative: the same value on every executor shows that
// the chunks and the order they are combined in do not depend on the threads.
TEST(Executor, ReduceEqualsTheSequentialOne) {
  std::vector<float> values(100'003);
  for (size_t i = 0; i < values.size(); ++i) values[i] = 1.0f / float(1 + (i * 7919) % 1000);
  const auto sum = [&](const Executor& executor, size_t grain) {
    return executor.reduce(
        0, values.size(), grain, 0.0f,
        [&](size_t first, size_t last) {
          float s = 0.0f;
          for (size_t i = first; i < last; ++i) s += values[i];
          return s;
        },
        [](float a, float b) { return a + b; });
  };
  const SequentialExecutor sequential;
  for (size_t grain : {1, 100, 4096, 200'000}) {
    const float want = sum(sequential, grain);
    for (const auto& executor : executors())
      for (int run = 0; run < 5; ++run)
        ASSERT_EQ(sum(*executor, grain), want) << name(*executor) << ", grain " << grain;
  }
  // Integers: the total itself, whatever the grain.
  for (const auto& executor : executors()) {
    const long total = executor->reduce(
        1, 10'001, 37, 0L,
        [](size_t first, size_t last) {
          long s = 0;
          for (size_t i = first; i < last; ++i) s += long(i);
          return s;
        },
        [](long a, long b) { return a + b; });
    EXPECT_EQ(total, 10'000L * 10'001L / 2) << name(*executor);
  }
  EXPECT_EQ(sequential.reduce(
                4, 4, 1, 42, [](size_t, size_t) { return 1; }, [](int a, int b) { return a + b; }),
            42)
      << "an empty range gives init";
}

// Loops inside chunks inside chunks, and a fork-join recursion, as a tree
// build makes them: no deadlock, every leaf once, never more threads than
// the executor has.
TEST(Executor, NestedLoopsFinishOnTheExecutorsThreads) {
  for (const auto& executor : executors()) {
    SCOPED_TRACE(name(*executor));
    std::mutex lock;
    std::set<std::thread::id> threads;
    std::vector<std::atomic<int>> runs(8 * 8 * 8);
    executor->for_each(0, 8, [&](size_t a) {
      executor->for_each(0, 8, [&](size_t b) {
        executor->for_each_range(0, 8, 3, [&](size_t first, size_t last) {
          for (size_t c = first; c < last; ++c) runs[(a * 8 + b) * 8 + c].fetch_add(1);
          const std::lock_guard hold(lock);
          threads.insert(std::this_thread::get_id());
        });
      });
    });
    for (size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i].load(), 1) << "leaf " << i;
    EXPECT_LE(int(threads.size()), executor->threads());

    // Fibonacci by fork-join, 12 levels deep: 233 leaves.
    std::atomic<int> leaves{0};
    const auto fib = [&](const auto& self, int n) -> long {
      if (n < 2) {
        leaves.fetch_add(1);
        return n;
      }
      long a = 0, b = 0;
      executor->invoke_both([&] { a = self(self, n - 1); }, [&] { b = self(self, n - 2); });
      return a + b;
    };
    EXPECT_EQ(fib(fib, 12), 144);
    EXPECT_EQ(leaves.load(), 233);
  }
}

// Two chunks, each waiting until the other has started: done only if two
// threads run them at once (the caller and a worker).
TEST(Executor, ParallelRunsChunksAtOnce) {
  const ParallelExecutor executor(2);
  std::atomic<int> started{0};
  std::atomic<bool> both{true};
  executor.for_each(0, 2, [&](size_t) {
    started.fetch_add(1);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (started.load() < 2) {
      if (std::chrono::steady_clock::now() > deadline) {
        both = false;  // no second thread came: fail, not hang
        return;
      }
      std::this_thread::yield();
    }
  });
  EXPECT_TRUE(both.load()) << "the second chunk never ran beside the first";
}

// The lowest throwing chunk's exception, as a plain loop would throw it;
// every chunk below it ran, none above it started after it threw.
TEST(Executor, RethrowsTheFirstChunksException) {
  for (const auto& executor : executors()) {
    SCOPED_TRACE(name(*executor));
    for (int run = 0; run < 20; ++run) {
      std::vector<std::atomic<int>> runs(200);
      try {
        executor->for_each(0, runs.size(), [&](size_t i) {
          runs[i].fetch_add(1);
          if (i == 37 || i == 38 || i == 150)
            throw std::runtime_error("chunk " + std::to_string(i));
        });
        ADD_FAILURE() << "for_each did not rethrow";
      } catch (const std::runtime_error& e) {
        ASSERT_STREQ(e.what(), "chunk 37");
      }
      for (size_t i = 0; i <= 37; ++i) ASSERT_EQ(runs[i].load(), 1) << "chunk " << i;
    }
    // invoke_both: a's exception, whether or not b ran (and threw) too.
    EXPECT_THROW(executor->invoke_both([] { throw std::logic_error("a"); },
                                       [] { throw std::runtime_error("b"); }),
                 std::logic_error);
    EXPECT_THROW(executor->invoke_both([] {}, [] { throw std::runtime_error("b"); }),
                 std::runtime_error);
    // A nested loop's exception reaches the outer caller; the executor keeps working.
    EXPECT_THROW(executor->for_each(0, 4,
                                    [&](size_t) {
                                      executor->for_each(0, 4, [](size_t j) {
                                        if (j == 2) throw std::runtime_error("inner");
                                      });
                                    }),
                 std::runtime_error);
    std::atomic<int> after{0};
    executor->for_each(0, 100, [&](size_t) { after.fetch_add(1); });
    EXPECT_EQ(after.load(), 100);
  }
}

// Many loops from several threads at once on one executor (the viewer's
// render thread and a bench may share the process's).
TEST(Executor, SharedByConcurrentCallers) {
  const ParallelExecutor executor(3);
  std::atomic<long> total{0};
  std::vector<std::thread> callers;
  for (int t = 0; t < 4; ++t)
    callers.emplace_back([&] {
      for (int round = 0; round < 50; ++round)
        executor.for_each(0, 10, [&](size_t i) { total.fetch_add(long(i)); });
    });
  for (std::thread& caller : callers) caller.join();
  EXPECT_EQ(total.load(), 4L * 50L * 45L);
}

// The SAH build on executors of more threads than chunks and than cores,
// with small chunks (dozens of forks, nested): the sequential tree each time.
TEST(Executor, SahBuildGivesTheSequentialTreeOnAnyExecutor) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  BinnedSahBuilder::Config config;
  config.min_chunk_triangles = 32;
  config.max_chunk_depth = 6;
  const BinnedSahBuilder builder(config);
  const BinaryBvh want = builder.build(*scene, SequentialExecutor());
  ASSERT_GT(want.pairs.size(), 1u);
  for (const auto& executor : executors())
    for (int run = 0; run < 10; ++run) {
      const BinaryBvh got = builder.build(*scene, *executor);
      ASSERT_TRUE(got == want) << name(*executor) << ", run " << run;
    }
}

}  // namespace
}  // namespace tracer
