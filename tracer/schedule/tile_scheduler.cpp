#include "tracer/schedule/tile_scheduler.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>

#include "tracer/base/error.h"

namespace tracer {

PixelRect TileGrid::tile(int index, int width, int height) const {
  const int x0 = (index % columns) * edge;
  const int y0 = (index / columns) * edge;
  return {x0, y0, std::min(width, x0 + edge), std::min(height, y0 + edge)};
}

TileGrid make_tile_grid(int width, int height, int threads, const TileSettings& settings) {
  TileGrid grid;
  if (width <= 0 || height <= 0) return grid;
  const double wanted_tiles = double(std::max(1, threads) * std::max(1, settings.tiles_per_thread));
  const int edge = int(std::sqrt(double(width) * double(height) / wanted_tiles));
  grid.edge = std::clamp(edge, std::max(1, settings.min_edge),
                         std::max({1, settings.min_edge, settings.max_edge}));
  grid.columns = (width + grid.edge - 1) / grid.edge;
  grid.rows = (height + grid.edge - 1) / grid.edge;
  return grid;
}

TileScheduler::TileScheduler(int threads, const TileSettings& settings)
    : threads_(threads), settings_(settings) {
  if (threads < 1) throw RenderError("tiles: needs at least one thread");
  if (threads > 1) pool_ = std::make_unique<ThreadPool>(threads - 1);
}

void TileScheduler::run(int width, int height, const RectJob& job) {
  const TileGrid grid = make_tile_grid(width, height, threads_, settings_);
  const int tiles = grid.count();
  if (tiles == 0) return;
  std::atomic<int> next_tile{0};
  std::mutex error_mutex;  // taken only when a tile throws
  std::exception_ptr first_error;
  // Every thread claims the next tile until none is left. A tile that throws
  // does not stop its thread: the other tiles still run, as in every scheduler.
  const auto claim_loop = [&] {
    for (int i = next_tile.fetch_add(1, std::memory_order_relaxed); i < tiles;
         i = next_tile.fetch_add(1, std::memory_order_relaxed)) {
      try {
        job(grid.tile(i, width, height));
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
      }
    }
  };
  // No more helpers than tiles the caller would not take itself.
  const int helpers = pool_ ? std::min(pool_->size(), tiles - 1) : 0;
  for (int i = 0; i < helpers; ++i) pool_->submit(claim_loop);
  claim_loop();
  if (helpers > 0) pool_->wait();  // the pool's mutex orders the workers' writes before ours
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace tracer
