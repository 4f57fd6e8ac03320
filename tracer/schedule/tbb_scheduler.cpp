#include "tracer/schedule/tbb_scheduler.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <exception>
#include <mutex>
#include <optional>

#include "tracer/base/error.h"

namespace tracer {

// TBB caps its workers at the machine's cores unless told otherwise:
// `--threads 8` on 2 cores must still get 8 threads, as the other schedulers
// give, so a global_control lifts the cap, but only then. It is process-wide
// and, with two alive at once, the smallest wins (TBB's rule): a limit set
// for every scheduler held a 2-thread scheduler to 1 thread while the
// bench's 1-thread one was alive (the schedulers table showed 1.00x).
struct TbbScheduler::Arena {
  explicit Arena(int threads) : arena(threads) {
    if (threads > tbb::info::default_concurrency())
      allow.emplace(tbb::global_control::max_allowed_parallelism, size_t(threads));
  }
  std::optional<tbb::global_control> allow;
  tbb::task_arena arena;
};

TbbScheduler::TbbScheduler(int threads, const TileSettings& settings)
    : threads_(threads), settings_(settings) {
  if (threads < 1) throw RenderError("tbb: needs at least one thread");
  arena_ = std::make_unique<Arena>(threads);
}

TbbScheduler::~TbbScheduler() = default;

void TbbScheduler::run(int width, int height, const RectJob& job) {
  const TileGrid grid = make_tile_grid(width, height, threads_, settings_);
  const int tiles = grid.count();
  if (tiles == 0) return;
  std::mutex error_mutex;  // taken only when a tile throws
  std::exception_ptr first_error;
  // One tile per task (simple_partitioner, grain 1), as the tile pool claims
  // them; TBB steals instead of counting. A tile that throws does not cancel
  // the others (TBB would): the Scheduler contract runs every tile.
  arena_->arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, tiles, 1),
        [&](const tbb::blocked_range<int>& range) {
          for (int i = range.begin(); i != range.end(); ++i) {
            try {
              job(grid.tile(i, width, height));
            } catch (...) {
              std::lock_guard lock(error_mutex);
              if (!first_error) first_error = std::current_exception();
            }
          }
        },
        tbb::simple_partitioner());
  });
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace tracer
