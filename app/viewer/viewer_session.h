#pragma once
// What the viewer shows and edits, without any window: the scene (loaded in
// the background), the settings the panel and the mouse edit, the render
// thread, the frame on screen, timings and screenshots. The GLFW window and
// the headless OSMesa test both drive one of these, once per UI frame.
#include <deque>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/io/reference_images.h"
#include "app/viewer/accuracy_points.h"
#include "app/viewer/results_table.h"
#include "app/viewer/view_bookmarks.h"
#include "app/viewer/view_reference.h"
#include "tracer/image/image.h"
#include "tracer/image/tone_mapping.h"
#include "tracer/render/background_renderer.h"
#include "tracer/render/progressive_accumulator.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/traversal_image.h"
#include "tracer/scene/automatic_view.h"
#include "tracer/scene/scene.h"

namespace tracelab {

// One finished frame's timings, for the panel's plot.
struct FrameTimes {
  double build_ms = 0.0;
  double render_ms = 0.0;
  double cpu_ms = 0.0;           // the render threads' CPU time (FrameStats::cpu_ms)
  double cpu_utilisation = 0.0;  // FrameStats::cpu_utilisation
  double upload_ms = 0.0;        // texture uploads of its rows, on the UI thread
  double frame_ms = 0.0;         // from the request to its last row on screen
};

class ViewerSession {
 public:
  static constexpr size_t kHistoryFrames = 300;

  // fixed_resolution: render at settings.width x height whatever the window
  // (the CLI gave a size); otherwise follow the window's image area.
  // render_nice: the render threads' nice increment (BackgroundRenderer),
  // the frames' and the reference's.
  ViewerSession(const tracer::RenderSettings& settings, bool fixed_resolution, int render_nice = 0);

  // --- The scene -----------------------------------------------------------
  void set_scene(std::shared_ptr<const tracer::Scene> scene, const std::string& path);
  // Loads on a thread of its own; the current scene stays until it succeeds.
  void open_scene(const std::string& path);
  bool loading_scene() const { return loading_.valid(); }
  const tracer::Scene* scene() const { return scene_.get(); }
  std::shared_ptr<const tracer::Scene> shared_scene() const { return scene_; }
  const std::string& scene_path() const { return scene_path_; }
  // The last load's error (the scene in place is unchanged) or its warnings.
  const std::string& scene_message() const { return scene_message_; }

  // --- What the user edits (the panel writes these directly) ---------------
  tracer::RenderSettings settings;   // width x height: the fixed resolution
  bool follow_window = true;         // render at the image area's size
  float resolution_scale = 1.0f;     // of that resolution
  bool preview_while_moving = true;  // lower resolution while the camera moves
  // Progressive accumulation: while the camera and settings stay still, more
  // passes (RenderSettings::pass) refine the frame on screen, up to this many
  // samples per pixel in all (default: the reference's, beyond which the
  // chart's errors would measure the reference's noise).
  bool accumulate = true;
  int max_accumulated_spp = kReferenceSpp;
  // The camera; unset: framed from the scene's box as `tracelab render` frames it.
  std::optional<tracer::CameraSettings> camera;

  // The camera as it renders now, made explicit so it can be moved.
  tracer::CameraSettings& editable_camera();
  tracer::CameraSettings shown_camera() const;
  void reset_camera() { camera = initial_camera_; }
  // Named views to go to (the panel's Views section; --view-file).
  ViewBookmarks bookmarks;
  // The user moved the camera during this UI frame.
  void camera_moved(double now_seconds) { moving_until_ = now_seconds + kMovingGraceSeconds; }

  // --- Lights (the panel's Lights section edits them) ----------------------
  // Where the point lights in use came from: the command line's --light
  // (the first scene only), the scene's default light fitted to its first
  // frame's camera (tracer::default_light), or the panel.
  enum class LightOrigin { command_line, fitted, edited };
  LightOrigin light_origin() const { return light_origin_; }
  const std::vector<tracer::PointLight>& lights() const { return lights_; }
  // Each edit is checked as --light is (tracer::within_light_range); false
  // and nothing changed when it is out of range. Any change restarts the frame.
  bool set_light(size_t index, const tracer::PointLight& light);
  void add_light();  // a key light near the eye, as the default one
  void remove_light(size_t index);
  // One more light at the eye, following the camera as it moves.
  bool headlight() const { return headlight_; }
  bool set_headlight(bool on, float intensity);
  float headlight_intensity() const { return headlight_intensity_; }
  // The lights the next frame uses: lights(), then the headlight.
  std::vector<tracer::PointLight> lights_in_use() const;

  // --- Once per UI frame -----------------------------------------------------
  struct Update {
    std::optional<tracer::BackgroundRenderer::RowSpan> rows;  // of shown_image() that changed
    bool frame_finished = false;                              // a frame completed or failed
    bool scene_changed = false;
    bool accuracy_changed = false;  // the reference improved or points were measured
  };
  // Sends the request for an image area of area_width x area_height pixels,
  // then collects finished rows and frames.
  Update update(int area_width, int area_height, double now_seconds);
  void record_upload_ms(double ms) { pending_upload_ms_ += ms; }
  // Renders the current configuration's pass 0 again (scripted runs count
  // whole frames); what was accumulated starts again.
  void restart(double now_seconds);

  // --- What is on screen -----------------------------------------------------
  const tracer::Image& shown_image() const { return shown_; }
  const tracer::TraversalImage& shown_costs() const { return shown_costs_; }
  // The settings of the frame on screen (at pass 0; its size is the frame in flight's).
  const tracer::RenderSettings& request() const { return configuration_; }
  // The pass of the frame requested last: 0, or the accumulation's next pass.
  int requested_pass() const { return request_.pass; }
  bool previewing() const { return previewing_; }
  tracer::BackgroundRenderer::Progress progress() const { return background_.progress(); }
  // The last frame that completed with the settings on screen now, at full
  // resolution; the one screenshots save.
  const std::optional<tracer::BackgroundRenderer::FinishedFrame>& last_complete() const {
    return last_complete_;
  }
  // Pass 0 of the configuration on screen now has completed (passes may follow).
  bool current_frame_complete() const {
    return last_complete_ && last_complete_->generation == configuration_generation_ &&
           !previewing_;
  }
  // What a screenshot saves: the shown image once complete, accumulated passes included.
  const tracer::Image& screenshot_image() const {
    return passes() > 1 ? shown_ : last_complete_->image;
  }
  // The same image as the display shows it with `tone`: tone mapped from its
  // linear radiance (the bytes above with the default settings).
  tracer::Image screenshot_image(const tracer::ToneMapping& tone) const;
  // The linear radiance of shown_image() when it is a whole frame (a pass 0
  // that completed, or the mean of the passes); nullptr while rows of a frame
  // in flight are on screen, which have only their bytes.
  const tracer::FloatImage* shown_linear() const {
    return shown_linear_current_ ? &shown_linear_ : nullptr;
  }
  const std::string& render_error() const { return render_error_; }
  const std::deque<FrameTimes>& history() const { return history_; }
  // The statistics of the passes in last_complete()'s configuration, summed
  // over them: render time, rays and tests of every pass, so that
  // rays / render time is their Mrays/s; the build (and tree_cached) is
  // pass 0's, the only pass that may build.
  const tracer::FrameStats& accumulated_stats() const { return accumulated_stats_; }
  // The passes accumulated_stats() sums.
  int accumulated_stats_passes() const { return accumulated_stats_passes_; }

  // --- Accumulation and accuracy ---------------------------------------------
  // Passes in the image on screen (0 until pass 0 completes; previews: 0).
  int passes() const { return accumulator_.passes(); }
  int accumulated_spp() const { return passes() * configuration_.spp; }
  // A pass after the first is rendering.
  bool accumulating() const { return request_.pass > 0 && !pass_received(); }
  // How the reference progresses beside the frames (docs/design/viewer.md,
  // "Priority"): both render at the same nice, never at the same time.
  //  - A new configuration's pass 0 never waits: it is sent at once, and a
  //    reference pass in flight is stopped (its finished passes stay).
  //  - A reference pass starts only while no frame renders, and then only
  //    when no accumulation pass is due.
  //  - While the reference is behind (not complete), accumulation pass k
  //    waits until the reference has at least k passes: the two alternate,
  //    so the image on screen never has more than one pass more than the
  //    reference, and the reference cannot starve.
  // True when the next accumulation pass is wanted but waits for the reference.
  bool accumulation_waits_for_reference() const {
    return accumulation_pass_wanted() && reference_behind();
  }
  // The mean of the passes on screen, in linear colour (tests compare it).
  tracer::FloatImage accumulated_linear() const { return accumulator_.mean(); }
  const ViewReference& reference() const { return reference_; }
  const AccuracyPoints& accuracy_points() const { return points_; }
  // configuration_label() of the settings on screen now.
  const std::string& configuration() const { return configuration_label_; }
  // Every full-resolution frame's times, per (scene, view, configuration).
  const ResultsTable& results() const { return results_; }

  // --- Screenshots -------------------------------------------------------------
  // "tracelab-<scene>-<stage>-<YYYYmmdd-HHMMSS><suffix>.png": saved by the
  // viewer once the current frame is complete. One stamp for a pair of
  // files (the image and the window) taken at one time.
  std::string screenshot_name(const std::string& suffix, const std::string& stamp) const;
  // Local time as screenshot names stamp it.
  static std::string screenshot_stamp();
  // "tracelab-<scene>-results-<YYYYmmdd-HHMMSS>.csv": the results table's export.
  std::string results_csv_name() const;

 private:
  static constexpr double kMovingGraceSeconds = 0.2;  // still "moving" this long after input
  static constexpr double kPreviewTargetMs = 30.0;    // a preview frame should take about this

  tracer::RenderSettings make_request(int area_width, int area_height, double now_seconds);
  void accept_loaded_scene();
  void install_scene(std::shared_ptr<const tracer::Scene> scene, const std::string& path,
                     tracer::AutomaticView automatic_view);
  void send(const tracer::RenderSettings& request, double now_seconds);
  bool pass_received() const { return received_generation_ == request_generation_; }
  bool frame_in_flight() const { return has_request_ && !pass_received(); }
  // The next accumulation pass would be sent now, but for the reference.
  bool accumulation_pass_wanted() const;
  // The reference of this view has fewer passes than the image on screen,
  // or renders one now, or has not started (the camera has not rested yet).
  bool reference_behind() const;
  void frame_finished(tracer::BackgroundRenderer::FinishedFrame frame, double now_seconds,
                      Update& update);
  void request_next_pass(double now_seconds);
  void update_reference(double now_seconds, Update& update);
  void add_point(const tracer::Image& image, double render_ms);

  std::shared_ptr<const tracer::Scene> scene_;
  std::string scene_path_;
  std::string scene_message_;
  struct LoadedScene {
    std::shared_ptr<const tracer::Scene> scene;
    tracer::AutomaticView automatic_view;
    std::vector<std::string> warnings;
  };
  std::future<LoadedScene> loading_;
  std::string loading_path_;

  tracer::AutomaticView automatic_view_;  // of scene_
  std::vector<tracer::PointLight> lights_;
  LightOrigin light_origin_ = LightOrigin::command_line;
  bool fit_lights_ = true;  // the next request fits the default light to its camera
  bool headlight_ = false;
  float headlight_intensity_ = 1.0f;

  std::optional<tracer::CameraSettings> initial_camera_;
  double moving_until_ = -1.0;
  bool previewing_ = false;
  double full_frame_ms_ = 0.0;  // the last full-resolution frame's render time

  tracer::BackgroundRenderer background_;
  tracer::RenderSettings configuration_;  // what is on screen: the request at pass 0
  std::string configuration_label_;
  uint64_t configuration_generation_ = 0;  // of its pass 0
  tracer::RenderSettings request_;         // the last request sent (pass 0 or a later pass)
  bool has_request_ = false;
  uint64_t request_generation_ = 0;
  uint64_t received_generation_ = 0;  // of the last frame taken that was asked for
  double request_time_ = 0.0;
  double pending_upload_ms_ = 0.0;

  tracer::Image shown_;
  tracer::FloatImage shown_linear_;  // shown_'s radiance, when shown_linear_current_
  bool shown_linear_current_ = false;
  tracer::TraversalImage shown_costs_;
  std::optional<tracer::BackgroundRenderer::FinishedFrame> last_complete_;
  std::string render_error_;
  std::deque<FrameTimes> history_;

  tracer::ProgressiveAccumulator accumulator_;
  double accumulated_ms_ = 0.0;  // render time of the passes on screen
  tracer::FrameStats accumulated_stats_;
  int accumulated_stats_passes_ = 0;
  ViewReference reference_;
  uint64_t reference_version_ = 0;  // the last one the points were measured against
  int measured_reference_spp_ = 0;
  AccuracyPoints points_;
  ResultsTable results_;
};

}  // namespace tracelab
