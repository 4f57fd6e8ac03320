#include "tracer/render/background_renderer.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>
#include <new>

#include "tracer/base/error.h"

namespace tracer {

BackgroundRenderer::BackgroundRenderer(int nice_increment) {
  control_.on_row_done = [this](const PixelRect& row) {
    std::lock_guard lock(rows_mutex_);
    finished_rows_.push_back(row);
  };
  worker_ = std::thread([this, nice_increment] { run(nice_increment); });
}

BackgroundRenderer::~BackgroundRenderer() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    control_.cancel = true;
  }
  wake_.notify_all();
  worker_.join();
}

void BackgroundRenderer::start_new_generation() {
  ++requested_;
  control_.cancel = true;  // the frame in flight, if any, is now stale
  wake_.notify_all();
}

uint64_t BackgroundRenderer::set_scene(std::shared_ptr<const Scene> scene) {
  std::lock_guard lock(mutex_);
  if (scene == scene_) return requested_;
  scene_ = std::move(scene);
  if (has_request_) start_new_generation();
  return requested_;
}

uint64_t BackgroundRenderer::request(const RenderSettings& settings) {
  std::lock_guard lock(mutex_);
  if (has_request_ && settings == settings_) return requested_;
  settings_ = settings;
  has_request_ = true;
  start_new_generation();
  return requested_;
}

uint64_t BackgroundRenderer::restart() {
  std::lock_guard lock(mutex_);
  if (has_request_) start_new_generation();
  return requested_;
}

void BackgroundRenderer::stop() {
  std::lock_guard lock(mutex_);
  if (!has_request_) return;
  has_request_ = false;  // the next request() starts a frame even with the same settings
  ++requested_;
  control_.cancel = true;
  idle_.notify_all();
}

BackgroundRenderer::Progress BackgroundRenderer::progress() const {
  std::lock_guard lock(mutex_);
  Progress p;
  p.generation = started_;
  p.busy = busy_;
  p.frames_completed = frames_completed_;
  p.pixels_done = control_.pixels_done.load(std::memory_order_relaxed);
  p.pixels_total = busy_ ? frame_pixels_ : 0;
  if (busy_)
    p.elapsed_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start_)
            .count();
  return p;
}

std::optional<BackgroundRenderer::RowSpan> BackgroundRenderer::take_finished_rows(
    Image& image, TraversalImage& costs) {
  std::lock_guard lock(rows_mutex_);
  if (finished_rows_.empty()) return std::nullopt;
  RowSpan span{work_image_.height, 0, false};
  if (image.width != work_image_.width || image.height != work_image_.height) {
    image = Image(work_image_.width, work_image_.height);
    span.resized = true;
  }
  if (costs.width != work_costs_.width || costs.height != work_costs_.height)
    costs.resize(work_costs_.width, work_costs_.height);
  for (const PixelRect& row : finished_rows_) {
    const size_t pixels = size_t(row.x1 - row.x0);
    std::memcpy(image.pixel(row.x0, row.y0), work_image_.pixel(row.x0, row.y0), pixels * 4);
    const size_t i = work_costs_.index(row.x0, row.y0);
    std::copy_n(&work_costs_.boxes[i], pixels, &costs.boxes[i]);
    std::copy_n(&work_costs_.triangles[i], pixels, &costs.triangles[i]);
    span.y0 = std::min(span.y0, row.y0);
    span.y1 = std::max(span.y1, row.y1);
  }
  finished_rows_.clear();
  return span;
}

std::optional<BackgroundRenderer::FinishedFrame> BackgroundRenderer::take_finished_frame() {
  std::lock_guard lock(mutex_);
  std::optional<FinishedFrame> frame = std::move(finished_);
  finished_.reset();
  return frame;
}

void BackgroundRenderer::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return quit_ || (!busy_ && (!has_request_ || started_ == requested_)); });
}

void BackgroundRenderer::run(int nice_increment) {
  // Linux keeps a nice value per thread, and new threads inherit it. Raising
  // it needs no privilege; failing to is harmless.
  if (nice_increment > 0)
    (void)setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)),
                      getpriority(PRIO_PROCESS, 0) + nice_increment);
  for (;;) {
    std::unique_lock lock(mutex_);
    idle_.notify_all();
    wake_.wait(lock, [&] { return quit_ || (has_request_ && started_ != requested_); });
    if (quit_) return;
    const uint64_t generation = requested_;
    const RenderSettings settings = settings_;
    const std::shared_ptr<const Scene> scene = scene_;
    started_ = generation;
    control_.cancel = false;  // under mutex_: a request after this line cancels this frame
    control_.pixels_done = 0;
    busy_ = scene != nullptr;
    frame_start_ = std::chrono::steady_clock::now();
    frame_pixels_ = (long long)(settings.width) * settings.height;
    lock.unlock();
    if (!scene) continue;  // nothing to render until a scene arrives

    FinishedFrame frame;
    frame.generation = generation;
    frame.settings = settings;
    try {
      validate_settings(settings);
      {
        std::lock_guard rows_lock(rows_mutex_);  // no reader is inside a row of the last frame
        finished_rows_.clear();
        if (work_image_.width != settings.width || work_image_.height != settings.height)
          work_image_ = Image(settings.width, settings.height);
        if (work_costs_.width != settings.width || work_costs_.height != settings.height)
          work_costs_.resize(settings.width, settings.height);
      }
      if (renderer_scene_ != scene) {
        renderer_.reset();  // free the old scene's structure first
        renderer_ = std::make_unique<Renderer>(scene);
        renderer_scene_ = scene;
      }
      frame.stats =
          renderer_->render(settings, work_image_, &control_, &work_costs_, &work_linear_);
    } catch (const InputError& e) {
      frame.error = e.what();
    } catch (const RenderError& e) {
      frame.error = std::string("render failed: ") + e.what();
    } catch (const std::bad_alloc&) {
      frame.error = "out of memory (try a smaller resolution or BVH depth)";
    }

    lock.lock();
    busy_ = false;
    if (!frame.error.empty() || frame.stats.complete) {
      if (frame.error.empty()) {
        ++frames_completed_;
        std::lock_guard rows_lock(rows_mutex_);
        frame.image = work_image_;
        frame.costs = work_costs_;
        frame.linear = work_linear_;
      }
      finished_ = std::move(frame);
    }
  }
}

}  // namespace tracer
