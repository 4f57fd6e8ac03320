#pragma once
// The reference for the view on screen, against which the panel's speed vs
// accuracy chart measures each frame. The CLI's reference quality
// (reference_images.h: 256 spp, depth 16, robust offsets, the frame's own
// light model), but rendered progressively: passes of kPassSpp samples on a
// render thread of its own, only while the camera rests, so the chart gets a
// first error after one pass instead of after minutes. A reference the CLI
// cached for exactly this view, light model and size is read instead.
// Changing a setting that does not change the picture's ground truth (stage,
// samples, depth, offsets, light samples within a light model) keeps it; a
// new camera, size, light, light model or scene starts again.
//
// Progress under load: the reference renders at the frames' own nice, never
// below (at nice 19 beside other work it sat at 0 spp for minutes), and the
// session starts a pass only while no frame renders (ViewerSession: a pass
// alternates with each accumulation pass while the reference is behind).
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tracer/image/image_error.h"
#include "tracer/render/background_renderer.h"
#include "tracer/render/progressive_accumulator.h"
#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracelab {

// What of the settings fixes the reference: the size, camera, lights, light
// model (light_samples 0 or 1: point or area lights) and shading constants.
// Everything else a reference overrides is reset to defaults.
tracer::RenderSettings view_of(const tracer::RenderSettings& settings);

class ViewReference {
 public:
  // Samples per pixel in one pass: 2, stratified (1 would put pass 0's
  // sample at the pixel centre), so the first error comes soon.
  static constexpr int kPassSpp = 2;
  // Views left (a resize, a camera moved and put back) whose passes are kept
  // for when they come back, about 17 MB each at 890x800. Past this, the
  // one with the fewest samples goes first: the sizes a resize drag passes
  // through have none.
  static constexpr size_t kKeptViews = 3;

  // render_nice: the render threads' nice increment, the frames' own.
  explicit ViewReference(int render_nice = 0);

  // While the camera rests: the reference for this scene and view (the
  // frame on screen's settings), with the pass or cache read that finished
  // taken in. Returns true when the view is new, i.e. everything measured
  // against the old reference means nothing any more.
  bool update(std::shared_ptr<const tracer::Scene> scene, const std::string& scene_file,
              const tracer::RenderSettings& settings);
  // Starts the next pass unless one renders or the reference is complete
  // (the session calls it only while no frame renders).
  void render_next_pass();
  // While the camera moves or a frame renders: stops the pass in flight; the
  // passes done stay for when the same view comes back.
  void pause();
  // A new scene: no view, nothing rendered, nothing to show.
  void reset();

  const tracer::RenderSettings& view() const { return view_; }
  bool has_view() const { return scene_ != nullptr; }
  int samples_per_pixel() const;  // 0: no pass yet
  int passes() const { return accumulator_.passes(); }
  // "point lights" or "area lights": the light model it renders.
  const char* light_model() const;
  int target_samples_per_pixel() const;
  bool complete() const;  // at the CLI's quality (rendered here or read from its cache)
  bool cached() const { return cached_; }
  bool rendering() const { return in_flight_; }
  // Changes whenever display() does.
  uint64_t version() const { return version_; }
  // The reference as errors compare it (tracer::to_display of its mean),
  // converted when asked for: a pass need not cost the UI thread anything.
  const tracer::DisplayImage& display() const;
  const std::string& error() const { return error_; }

 private:
  void take_finished_pass();
  void take_cached();
  // Keeps the view on screen aside and brings back `view`'s passes if they
  // were kept; returns true if they were.
  bool swap_view(const std::shared_ptr<const tracer::Scene>& scene,
                 const tracer::RenderSettings& view);

  struct KeptView {
    std::shared_ptr<const tracer::Scene> scene;
    tracer::RenderSettings view;
    tracer::RenderSettings reference;
    tracer::ProgressiveAccumulator accumulator;
    bool cached = false;
    std::optional<tracer::FloatImage> cached_image;
    int samples() const { return cached ? reference.spp : accumulator.passes() * kPassSpp; }
  };
  std::vector<KeptView> kept_;   // oldest first
  bool kept_view_back_ = false;  // the last new view was one of kept_

  tracer::BackgroundRenderer renderer_;
  std::shared_ptr<const tracer::Scene> scene_;
  tracer::RenderSettings view_;       // view_of(the settings it is for)
  tracer::RenderSettings reference_;  // the full reference's settings (reference_settings)
  tracer::ProgressiveAccumulator accumulator_;
  std::future<std::optional<tracer::FloatImage>> cache_lookup_;
  bool cached_ = false;
  bool in_flight_ = false;
  uint64_t generation_ = 0;  // of the pass in flight
  uint64_t version_ = 0;
  std::optional<tracer::FloatImage> cached_image_;
  mutable tracer::DisplayImage display_;
  mutable uint64_t display_version_ = 0;  // the version display_ shows
  std::string error_;
};

}  // namespace tracelab
