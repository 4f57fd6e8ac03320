// The schedulers (scheduler.h): disjoint rectangles covering the frame, each
// pixel exactly once, for any thread count, and errors passed back to run().
// In tracelab_thread_tests, which CI runs under ThreadSanitizer.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tracer/schedule/queue_scheduler.h"
#include "tracer/schedule/row_thread_scheduler.h"
#include "tracer/schedule/sequential_scheduler.h"
#if defined(TRACELAB_HAS_TBB)
#include "tracer/schedule/tbb_scheduler.h"
#endif
#include "tracer/schedule/tile_scheduler.h"

namespace tracer {
namespace {

// Runs the scheduler over width x height and checks every pixel was handed to
// exactly one job, inside the frame.
void expect_covers_once(Scheduler& scheduler, int width, int height) {
  SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
  std::vector<std::atomic<int>> visits(size_t(width) * size_t(height));
  std::atomic<int> bad_rects{0};
  scheduler.run(width, height, [&](const PixelRect& r) {
    if (r.x0 < 0 || r.y0 < 0 || r.x1 > width || r.y1 > height || r.x0 >= r.x1 || r.y0 >= r.y1) {
      bad_rects.fetch_add(1);
      return;
    }
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) visits[size_t(y) * size_t(width) + size_t(x)].fetch_add(1);
  });
  EXPECT_EQ(bad_rects.load(), 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      ASSERT_EQ(visits[size_t(y) * size_t(width) + size_t(x)].load(), 1)
          << "pixel (" << x << ", " << y << ")";
}

TEST(QueueScheduler, CoversEveryRowOnce) {
  for (int threads : {1, 2, 3, 64}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    QueueScheduler scheduler(threads);
    EXPECT_EQ(scheduler.threads(), threads);
    for (int height : {1, 7, 36, 97, 768}) expect_covers_once(scheduler, 5, height);
  }
}

TEST(QueueScheduler, MoreThreadsThanRows) {
  QueueScheduler scheduler(64);
  for (int height : {1, 2, 5, 63}) expect_covers_once(scheduler, 9, height);
}

TEST(QueueScheduler, EmptyFrame) {
  QueueScheduler scheduler(3);
  int calls = 0;
  scheduler.run(10, 0, [&](const PixelRect&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(RowThreadScheduler, CoversEachRowOnce) {
  RowThreadScheduler scheduler;
  for (int height : {1, 3, 48}) expect_covers_once(scheduler, 6, height);
  // One job per row, each a full row.
  std::atomic<int> jobs{0};
  std::atomic<int> full_rows{0};
  scheduler.run(11, 20, [&](const PixelRect& r) {
    jobs.fetch_add(1);
    full_rows.fetch_add(r.x0 == 0 && r.x1 == 11 && r.y1 == r.y0 + 1);
  });
  EXPECT_EQ(jobs.load(), 20);
  EXPECT_EQ(full_rows.load(), 20);
}

TEST(SequentialScheduler, RowsInOrderOnCallingThread) {
  SequentialScheduler scheduler;
  expect_covers_once(scheduler, 4, 25);
  std::vector<int> rows;
  const std::thread::id caller = std::this_thread::get_id();
  bool other_thread = false;
  scheduler.run(8, 12, [&](const PixelRect& r) {
    other_thread = other_thread || std::this_thread::get_id() != caller;
    EXPECT_EQ(r.x0, 0);
    EXPECT_EQ(r.x1, 8);
    for (int y = r.y0; y < r.y1; ++y) rows.push_back(y);
  });
  EXPECT_FALSE(other_thread);
  std::vector<int> expected(12);
  for (int y = 0; y < 12; ++y) expected[size_t(y)] = y;
  EXPECT_EQ(rows, expected);
}

TEST(TileScheduler, CoversEveryPixelOnce) {
  for (int threads : {1, 2, 3, 8}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    TileScheduler scheduler(threads);
    EXPECT_EQ(scheduler.threads(), threads);
    for (auto [width, height] :
         {std::pair{1, 1}, {1, 97}, {97, 1}, {33, 31}, {101, 67}, {1024, 768}})
      expect_covers_once(scheduler, width, height);
  }
}

TEST(TileScheduler, MoreThreadsThanTiles) {
  TileScheduler scheduler(16);
  for (auto [width, height] : {std::pair{1, 1}, {3, 2}, {5, 9}})
    expect_covers_once(scheduler, width, height);
}

TEST(TileScheduler, EmptyFrame) {
  TileScheduler scheduler(3);
  int calls = 0;
  scheduler.run(0, 10, [&](const PixelRect&) { ++calls; });
  scheduler.run(10, 0, [&](const PixelRect&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(TileScheduler, SquareTilesAboutEightPerThread) {
  const TileGrid report_frame = make_tile_grid(1024, 768, 2);
  EXPECT_EQ(report_frame.edge, 32) << "at most 32 pixels";
  EXPECT_EQ(report_frame.count(), 32 * 24);
  const TileGrid small = make_tile_grid(64, 64, 2);
  EXPECT_EQ(small.edge, 16);
  EXPECT_EQ(small.count(), 16) << "8 per thread";
  const TileGrid tiny = make_tile_grid(6, 5, 8);
  EXPECT_EQ(tiny.edge, 4) << "at least 4 pixels";
  EXPECT_EQ(tiny.count(), 4);
  const PixelRect last = tiny.tile(3, 6, 5);
  EXPECT_EQ(last.x0, 4);
  EXPECT_EQ(last.y0, 4);
  EXPECT_EQ(last.x1, 6);
  EXPECT_EQ(last.y1, 5);
}

TEST(TileScheduler, CallingThreadWorksToo) {
  TileScheduler scheduler(2);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> on_caller{0};
  std::atomic<int> elsewhere{0};
  for (int frame = 0; frame < 20; ++frame)
    scheduler.run(256, 256, [&](const PixelRect&) {
      (std::this_thread::get_id() == caller ? on_caller : elsewhere).fetch_add(1);
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    });
  EXPECT_GT(on_caller.load(), 0);
  EXPECT_GT(elsewhere.load(), 0) << "the pool worker never claimed a tile";
  EXPECT_EQ(on_caller.load() + elsewhere.load(), 20 * make_tile_grid(256, 256, 2).count());
}

// Every tile but the failing one runs; the first exception comes back once
// all have finished, and the scheduler works again on the next frame.
TEST(TileScheduler, RethrowsAfterTheRestFinish) {
  for (int threads : {1, 3}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    TileScheduler scheduler(threads);
    const int width = 70, height = 50;
    std::vector<std::atomic<int>> done(size_t(width * height));
    try {
      scheduler.run(width, height, [&](const PixelRect& r) {
        if (r.x0 <= 10 && 10 < r.x1 && r.y0 <= 20 && 20 < r.y1)
          throw std::runtime_error("pixel (10, 20)");
        for (int y = r.y0; y < r.y1; ++y)
          for (int x = r.x0; x < r.x1; ++x) done[size_t(y * width + x)].fetch_add(1);
      });
      ADD_FAILURE() << "run() did not rethrow";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "pixel (10, 20)");
    }
    const TileGrid grid = make_tile_grid(width, height, threads);
    int missing = 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) missing += done[size_t(y * width + x)].load() == 0;
    EXPECT_EQ(missing, grid.edge * grid.edge) << "only the failing tile may be missing";
    expect_covers_once(scheduler, width, height);
  }
}

// scheduler.h: run() "rethrows the first exception a job threw (after the rest finish)".
TEST(Scheduler, RethrowsAfterTheRestFinish) {
  std::vector<std::pair<std::string, std::unique_ptr<Scheduler>>> schedulers;
  schedulers.emplace_back("sequential", std::make_unique<SequentialScheduler>());
  schedulers.emplace_back("row-threads", std::make_unique<RowThreadScheduler>());
  schedulers.emplace_back("queue 1", std::make_unique<QueueScheduler>(1));
  schedulers.emplace_back("queue 3", std::make_unique<QueueScheduler>(3));
  for (auto& [name, scheduler] : schedulers) {
    SCOPED_TRACE(name);
    const int height = 40;
    std::vector<std::atomic<int>> done(height);
    try {
      scheduler->run(3, height, [&](const PixelRect& r) {
        for (int y = r.y0; y < r.y1; ++y) {
          if (y == 5) throw std::runtime_error("row 5 failed");
          done[size_t(y)].fetch_add(1);
        }
      });
      ADD_FAILURE() << "run() did not rethrow";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "row 5 failed");
    }
    int finished = 0;
    for (int y = 6; y < height; ++y) finished += done[size_t(y)].load();
    // Rows after 5 that share no job with it must all have run.
    EXPECT_GE(finished, height - 6 - 1) << "rows after the failing one were abandoned";
  }
}

#if defined(TRACELAB_HAS_TBB)
TEST(TbbScheduler, CoversEveryPixelOnce) {
  for (int threads : {1, 2, 3, 8}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    TbbScheduler scheduler(threads);
    EXPECT_EQ(scheduler.threads(), threads);
    for (auto [width, height] :
         {std::pair{1, 1}, {1, 97}, {97, 1}, {33, 31}, {101, 67}, {1024, 768}})
      expect_covers_once(scheduler, width, height);
  }
}

TEST(TbbScheduler, TheTileSchedulersTiles) {
  TbbScheduler scheduler(2);
  std::mutex mutex;
  int calls = 0;
  scheduler.run(1024, 768, [&](const PixelRect& r) {
    std::lock_guard lock(mutex);
    ++calls;
    EXPECT_LE(r.x1 - r.x0, make_tile_grid(1024, 768, 2).edge);
  });
  EXPECT_EQ(calls, make_tile_grid(1024, 768, 2).count());
}

TEST(TbbScheduler, EmptyFrame) {
  TbbScheduler scheduler(3);
  int calls = 0;
  scheduler.run(0, 10, [&](const PixelRect&) { ++calls; });
  scheduler.run(10, 0, [&](const PixelRect&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

// TBB's thread limit is process-wide and the smallest one alive wins: a
// limit set by every scheduler held a 2-thread one to a single thread while a
// 1-thread one was alive (as in the bench's round-robin). Each job waits, up
// to a few seconds, until a second thread has come.
TEST(TbbScheduler, TwoThreadsBesideAOneThreadScheduler) {
  const TbbScheduler one(1);
  TbbScheduler two(2);
  std::mutex mutex;
  std::condition_variable second_thread;
  std::set<std::thread::id> threads;
  bool gave_up = false;
  two.run(64, 64, [&](const PixelRect&) {
    std::unique_lock lock(mutex);
    threads.insert(std::this_thread::get_id());
    if (threads.size() >= 2) second_thread.notify_all();
    if (!gave_up &&
        !second_thread.wait_for(lock, std::chrono::seconds(5), [&] { return threads.size() >= 2; }))
      gave_up = true;
  });
  EXPECT_GE(threads.size(), 2u) << "the 2-thread scheduler ran its tiles on one thread";
}

TEST(TbbScheduler, RethrowsAfterTheRestFinish) {
  TbbScheduler scheduler(2);
  const int width = 70, height = 50;
  std::vector<std::atomic<int>> done(size_t(width * height));
  EXPECT_THROW(scheduler.run(width, height,
                             [&](const PixelRect& r) {
                               if (r.x0 <= 10 && 10 < r.x1 && r.y0 <= 20 && 20 < r.y1)
                                 throw std::runtime_error("pixel (10, 20)");
                               for (int y = r.y0; y < r.y1; ++y)
                                 for (int x = r.x0; x < r.x1; ++x)
                                   done[size_t(y * width + x)].fetch_add(1);
                             }),
               std::runtime_error);
  int rendered = 0;
  for (const auto& d : done) rendered += d.load();
  const TileGrid grid = make_tile_grid(width, height, 2);
  EXPECT_EQ(rendered, width * height - grid.edge * grid.edge) << "every other tile still ran";
}
#endif

}  // namespace
}  // namespace tracer
