#pragma once
// Renders frames on a thread of its own, for the viewer: the caller's (UI)
// thread never waits for the tracer. The latest request wins: a request that
// changes anything cancels the frame in flight, which stops within a pixel's
// time, and starts again. Finished rows can be taken while a frame is still
// rendering, so a minute-long frame appears row by row.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tracer/image/float_image.h"
#include "tracer/image/image.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/renderer.h"
#include "tracer/render/traversal_image.h"
#include "tracer/scene/scene.h"

namespace tracer {

class BackgroundRenderer {
 public:
  struct Progress {
    uint64_t generation = 0;  // the frame in flight, or the last one started
    bool busy = false;        // a frame is rendering
    long long pixels_done = 0;
    long long pixels_total = 0;
    double elapsed_ms = 0.0;        // since the frame in flight started
    uint64_t frames_completed = 0;  // frames that rendered to the end, ever
  };

  struct FinishedFrame {
    uint64_t generation = 0;
    RenderSettings settings;
    FrameStats stats;
    Image image;  // empty when error is set
    TraversalImage costs;
    FloatImage linear;  // the unclamped linear colour (Renderer::render's linear)
    std::string error;  // why the frame could not render (bad settings, refused thread)
  };

  // Rows taken by take_finished_rows: y0 <= y < y1 changed in the caller's image.
  struct RowSpan {
    int y0 = 0;
    int y1 = 0;
    bool resized = false;  // the caller's image took a new size (all of it changed)
  };

  // Nice value for the render thread and every thread it starts (pools,
  // row threads inherit it): above 0 the caller's UI thread wins the cores
  // whenever it needs them, and the tracer has them the rest of the time.
  explicit BackgroundRenderer(int nice_increment = 0);
  ~BackgroundRenderer();  // cancels the frame in flight and joins the thread
  BackgroundRenderer(const BackgroundRenderer&) = delete;
  BackgroundRenderer& operator=(const BackgroundRenderer&) = delete;

  // Each of these cancels the frame in flight when it changes something, and
  // returns the generation that frames with the new state will carry.
  uint64_t set_scene(std::shared_ptr<const Scene> scene);
  uint64_t request(const RenderSettings& settings);
  // Renders the current request once more (a scripted run counts frames).
  uint64_t restart();
  // Cancels the frame in flight and renders nothing until the next request
  // (the viewer's reference, while the camera moves).
  void stop();

  Progress progress() const;
  // Copies the rows finished since the last call into image and costs (both
  // resized to the frame in flight when needed).
  std::optional<RowSpan> take_finished_rows(Image& image, TraversalImage& costs);
  // The last frame that completed or failed since the last call.
  std::optional<FinishedFrame> take_finished_frame();
  // Blocks until no frame is in flight and none is requested (for tests and
  // scripted runs; the UI never calls it).
  void wait_idle();

 private:
  void run(int nice_increment);
  void start_new_generation();  // with mutex_ held

  mutable std::mutex mutex_;
  std::condition_variable wake_;  // the worker waits for a request
  std::condition_variable idle_;  // wait_idle waits for the worker
  std::shared_ptr<const Scene> scene_;
  RenderSettings settings_;
  bool has_request_ = false;
  uint64_t requested_ = 0;  // generation asked for
  uint64_t started_ = 0;    // generation the worker took
  bool busy_ = false;
  bool quit_ = false;
  std::chrono::steady_clock::time_point frame_start_;
  long long frame_pixels_ = 0;  // of the frame in flight
  std::optional<FinishedFrame> finished_;
  uint64_t frames_completed_ = 0;

  // The frame in flight. Workers write work_image_ without a lock; a row is
  // read by the caller only after its worker listed it in finished_rows_
  // (under rows_mutex_), and the list is cleared, under the same lock, before
  // a new frame writes any pixel again.
  RenderControl control_;
  std::mutex rows_mutex_;
  std::vector<PixelRect> finished_rows_;
  Image work_image_;
  TraversalImage work_costs_;
  FloatImage work_linear_;  // read only by the worker, and copied out when the frame completes

  std::unique_ptr<Renderer> renderer_;  // used by the worker thread only
  std::shared_ptr<const Scene> renderer_scene_;
  std::thread worker_;
};

}  // namespace tracer
