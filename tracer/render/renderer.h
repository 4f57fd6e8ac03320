#pragma once
// Renders frames of one scene. Keeps the accel structure and the
// scheduler (with its thread pool) alive between frames and rebuilds each only
// when a setting it depends on changes.
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "tracer/accel/accel.h"
#include "tracer/image/display_encoding.h"  // encode_channel: a frame's bytes
#include "tracer/image/float_image.h"
#include "tracer/image/image.h"
#include "tracer/render/area_lights.h"
#include "tracer/render/ray_tree.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/traversal_image.h"
#include "tracer/render/whitted_shader.h"
#include "tracer/scene/automatic_view.h"
#include "tracer/scene/scene.h"
#include "tracer/schedule/scheduler.h"

namespace tracer {

// Shared with whoever watches a frame (the viewer's UI thread).
struct RenderControl {
  // Set to stop the frame: every worker checks it before each pixel, so a
  // minute-long sequential frame stops within a pixel's time.
  std::atomic<bool> cancel{false};
  std::atomic<long long> pixels_done{0};
  // Called on a worker thread after it finished a row of a rectangle. Those
  // pixels are not written again during this frame.
  std::function<void(const PixelRect&)> on_row_done;
};

struct FrameStats {
  double build_ms = 0.0;  // time to build the accel structure; 0 if it was reused
  // The structure came from an earlier frame (same structure and tree
  // settings); tree_build_ms is what building it took then, so a cached tree
  // can say so instead of reading 0 ms.
  bool tree_cached = false;
  double tree_build_ms = 0.0;
  double render_ms = 0.0;  // wall time
  // CPU time of the threads that rendered, summed over them (their thread
  // CPU clocks around each rectangle): at most render_ms x threads.
  double cpu_ms = 0.0;
  bool complete = true;  // false when cancelled
  RayCounts rays;
  TraversalCounters traversal;
  AccelStats accel;
  int threads = 1;  // workers the scheduler used (row-threads: one per row)
  int cores = 1;    // cores those workers could run on at once: threads, at most the machine's

  double mrays_per_second() const {
    return render_ms > 0.0 ? double(rays.total()) / (render_ms * 1e3) : 0.0;
  }
  // cpu_ms / (render_ms x cores): about 1 when the workers had those cores
  // to themselves, well below when another process took some (or the work
  // ran out before the frame's end).
  double cpu_utilisation() const {
    return render_ms > 0.0 ? cpu_ms / (render_ms * double(cores)) : 0.0;
  }
};

class Renderer {
 public:
  explicit Renderer(std::shared_ptr<const Scene> scene);
  ~Renderer();

  // Builds what the settings need; returns the build time in ms (0 if reused).
  // Throws InputError for unknown names or impossible numbers.
  double prepare(const RenderSettings& settings);
  // Renders into image (resized to the settings), and each pixel's traversal
  // cost into costs when given. Throws RenderError when the scheduler cannot
  // run (e.g. the system refuses a thread).
  // linear, when given, receives each pixel's linear radiance (the mean of
  // its samples) before clamping and encoding: for references and errors.
  FrameStats render(const RenderSettings& settings, Image& image, RenderControl* control = nullptr,
                    TraversalImage* costs = nullptr, FloatImage* linear = nullptr);
  // render() with every ray asked of accel instead of the prepared structure:
  // a wrapper that watches the frame's calls (the bench's recorder,
  // app/bench/recorded_rays.h). accel must answer as accelerator() does; the
  // frame takes the path accel's traces_packets() chooses, as render() does.
  FrameStats render_through(const Accel& accel, const RenderSettings& settings, Image& image,
                            RenderControl* control = nullptr, FloatImage* linear = nullptr);
  // render() of the pixels inside region only; the rest of image and linear
  // keep what they held. A pixel's samples are f(seed, pixel, sample), so
  // each pixel is the one render() gives, and a frame rendered in regions
  // (by several processes: app/distributed) is the whole frame bit for bit.
  // Throws InputError for a region outside the image, or empty.
  FrameStats render_region(const RenderSettings& settings, const PixelRect& region, Image& image,
                           FloatImage* linear = nullptr, RenderControl* control = nullptr);

  // The rays pixel (x, y) of a frame with these settings traces, recorded
  // (ray_tree.h), and its radiance: every sample of the pixel, each ray
  // traced alone, as render() traces them without packets (a packet's hits
  // are its rays' bit for bit). Builds what prepare() builds but the
  // scheduler. Throws InputError as prepare() does, and for a pixel outside
  // the image.
  RayTree trace_pixel(const RenderSettings& settings, int x, int y);

  const Scene& scene() const { return *scene_; }
  const Accel& accelerator() const { return *accel_; }
  // The camera and shading a frame with these settings uses: with no camera
  // or no light, the automatic ones (automatic_view.h).
  CameraSettings camera_for(const RenderSettings& settings) const;
  ShadingSettings shading_for(const RenderSettings& settings) const;

 private:
  double prepare_accel(const RenderSettings& settings);  // prepare() without the scheduler
  // render() on a prepared renderer, every ray asked of accel.
  // region: the pixels to render, inside the image.
  FrameStats render_frame(const Accel& accel, const RenderSettings& settings,
                          const PixelRect& region, Image& image, RenderControl* control,
                          TraversalImage* costs, FloatImage* linear);

  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<Accel> accel_;
  std::string accel_key_;
  double accel_build_ms_ = 0.0;  // what building accel_ took
  bool accel_reused_ = false;    // the last prepare kept accel_
  std::unique_ptr<Scheduler> scheduler_;
  std::string scheduler_key_;
  // What every frame derives from the scene, computed once: each is a pass
  // over all triangles.
  AutomaticView automatic_view_;  // the camera and light when the settings give none
  float ray_offset_ = 1e-4f;
  AreaLights area_lights_;
};

// Checks every number and name; throws InputError naming the offending field.
void validate_settings(const RenderSettings& settings);
// Throws InputError naming the flag (--pixel, the viewer's --inspect) when
// (x, y) lies outside the settings' image.
void validate_pixel(const RenderSettings& settings, int x, int y, const char* flag = "--pixel");

}  // namespace tracer
