#include "app/viewer/viewer_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "app/io/scene_files.h"
#include "tracer/base/error.h"
#include "tracer/geometry/camera.h"
#include "tracer/render/stage_table.h"
#include "tracer/scene/scene_reader.h"

namespace tracelab {
namespace {

int scaled_edge(int edge, float scale) {
  return std::clamp(int(std::lround(double(edge) * double(scale))), 1,
                    tracer::RenderSettings::kImageEdgeRange.max);
}

// "YYYYmmdd-HHMMSS", local time: the screenshots' and exports' stamp.
std::string local_time_stamp() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  return stamp;
}

}  // namespace

ViewerSession::ViewerSession(const tracer::RenderSettings& initial, bool fixed_resolution,
                             int render_nice)
    : settings(initial),
      follow_window(!fixed_resolution),
      camera(initial.camera),
      lights_(initial.lights),
      fit_lights_(initial.lights.empty()),
      initial_camera_(initial.camera),
      background_(render_nice),
      reference_(render_nice) {
  settings.camera.reset();  // the session's camera and lights are the ones that move
  settings.lights.clear();
}

void ViewerSession::set_scene(std::shared_ptr<const tracer::Scene> scene, const std::string& path) {
  tracer::AutomaticView view = tracer::automatic_view(*scene);
  install_scene(std::move(scene), path, std::move(view));
}

void ViewerSession::install_scene(std::shared_ptr<const tracer::Scene> scene,
                                  const std::string& path, tracer::AutomaticView automatic_view) {
  const bool first = scene_ == nullptr;
  scene_ = std::move(scene);
  scene_path_ = path;
  automatic_view_ = std::move(automatic_view);
  // A camera or lights given for the first scene (or placed in it) mean nothing here.
  if (!first) {
    initial_camera_.reset();
    fit_lights_ = true;
  }
  camera = initial_camera_;
  last_complete_.reset();
  full_frame_ms_ = 0.0;
  accumulator_.reset();
  // The old scene's points and reference mean nothing here (the results
  // table keeps its rows: they name their scene).
  points_.clear();
  reference_.reset();
  reference_version_ = reference_.version();
  measured_reference_spp_ = 0;
  background_.set_scene(scene_);
  has_request_ = false;  // the next update sends pass 0 for the new scene
}

void ViewerSession::open_scene(const std::string& path) {
  if (loading_.valid()) return;  // one load at a time
  loading_path_ = path.empty() ? default_scene_path() : path;
  scene_message_ = "loading " + loading_path_ + " ...";
  loading_ = std::async(std::launch::async, [file = loading_path_] {
    LoadedScene loaded;
    loaded.scene = std::make_shared<const tracer::Scene>(tracer::load_scene_file(
        file, [&](const std::string& warning) { loaded.warnings.push_back(warning); }));
    loaded.automatic_view = tracer::automatic_view(*loaded.scene);
    return loaded;
  });
}

void ViewerSession::accept_loaded_scene() {
  if (!loading_.valid() || loading_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return;
  try {
    LoadedScene loaded = loading_.get();
    scene_message_.clear();
    for (const std::string& warning : loaded.warnings)
      scene_message_ += (scene_message_.empty() ? "warning: " : "\nwarning: ") + warning;
    install_scene(std::move(loaded.scene), loading_path_, std::move(loaded.automatic_view));
  } catch (const tracer::InputError& e) {
    scene_message_ = std::string("not loaded (the scene shown is unchanged): ") + e.what();
  } catch (const std::bad_alloc&) {
    scene_message_ = "not loaded (the scene shown is unchanged): out of memory: " + loading_path_;
  }
}

tracer::CameraSettings ViewerSession::shown_camera() const {
  if (camera) return *camera;
  // What Renderer::camera_for does for an unset camera, at the request's aspect.
  const float aspect = request_.height > 0 ? float(request_.width) / float(request_.height) : 1.0f;
  return tracer::automatic_camera(automatic_view_, settings.vertical_fov_degrees, aspect);
}

bool ViewerSession::set_light(size_t index, const tracer::PointLight& light) {
  if (index >= lights_.size() || !tracer::within_light_range(light)) return false;
  if (lights_[index] != light) light_origin_ = LightOrigin::edited;
  lights_[index] = light;
  return true;
}

void ViewerSession::add_light() {
  // The key light near the eye, even in a scene with emitters.
  tracer::AutomaticView without_emitters = automatic_view_;
  without_emitters.emitter_light.reset();
  lights_.push_back(tracer::default_light(without_emitters, shown_camera()));
  light_origin_ = LightOrigin::edited;
}

void ViewerSession::remove_light(size_t index) {
  if (index >= lights_.size()) return;
  lights_.erase(lights_.begin() + std::ptrdiff_t(index));
  light_origin_ = LightOrigin::edited;
}

bool ViewerSession::set_headlight(bool on, float intensity) {
  if (!(intensity >= 0.0f && intensity <= tracer::kMaxLightIntensity)) return false;
  headlight_ = on;
  headlight_intensity_ = intensity;
  return true;
}

std::vector<tracer::PointLight> ViewerSession::lights_in_use() const {
  std::vector<tracer::PointLight> in_use = lights_;
  if (headlight_) in_use.push_back({shown_camera().eye, headlight_intensity_});
  return in_use;
}

tracer::CameraSettings& ViewerSession::editable_camera() {
  if (!camera) camera = shown_camera();
  return *camera;
}

tracer::RenderSettings ViewerSession::make_request(int area_width, int area_height,
                                                   double now_seconds) {
  tracer::RenderSettings r = settings;
  const int width = follow_window ? std::max(area_width, 1) : settings.width;
  const int height = follow_window ? std::max(area_height, 1) : settings.height;
  float scale = resolution_scale;
  previewing_ = false;
  const bool moving = now_seconds < moving_until_;
  if (moving && preview_while_moving && full_frame_ms_ > kPreviewTargetMs) {
    // Halve the edge until the frame should take about kPreviewTargetMs.
    float preview = 1.0f;
    while (preview > 0.125f && full_frame_ms_ * preview * preview > kPreviewTargetMs)
      preview *= 0.5f;
    previewing_ = preview < 1.0f;
    scale *= preview;
  }
  r.width = scaled_edge(width, scale);
  r.height = scaled_edge(height, scale);
  r.camera = camera;
  // The camera this frame sees through, and the light `tracelab render` gives it.
  const tracer::CameraSettings seen =
      camera ? *camera
             : tracer::automatic_camera(automatic_view_, settings.vertical_fov_degrees,
                                        float(r.width) / float(r.height));
  const tracer::PointLight fitted = tracer::default_light(automatic_view_, seen);
  // The default light follows the automatic camera (a new window shape);
  // once the camera moves it stays where it is.
  if (fit_lights_ || (light_origin_ == LightOrigin::fitted && !camera)) {
    lights_ = scene_->lights.empty() ? std::vector<tracer::PointLight>{fitted} : scene_->lights;
    light_origin_ = LightOrigin::fitted;
    fit_lights_ = false;
  }
  r.lights = lights_;
  if (headlight_) r.lights.push_back({seen.eye, headlight_intensity_});
  if (r.lights.size() == 1 && r.lights[0] == fitted) {
    // What the renderer does with none: the same image, and the same key for
    // a reference `tracelab render` cached.
    r.lights.clear();
  } else if (r.lights.empty()) {
    // The renderer reads no lights as the default light: none is one of no intensity.
    r.lights.push_back({seen.eye, 0.0f});
  }
  return r;
}

void ViewerSession::send(const tracer::RenderSettings& request, double now) {
  request_ = request;
  has_request_ = true;
  request_generation_ = background_.request(request_);
  request_time_ = now;
  pending_upload_ms_ = 0.0;
}

void ViewerSession::restart(double now) {
  accumulator_.reset();
  reference_.pause();  // pass 0 never shares the cores with the reference
  if (request_.pass != 0) {
    send(configuration_, now);
  } else {
    request_generation_ = background_.restart();
    request_time_ = now;
    pending_upload_ms_ = 0.0;
  }
  configuration_generation_ = request_generation_;
}

ViewerSession::Update ViewerSession::update(int area_width, int area_height, double now) {
  Update u;
  const tracer::Scene* before = scene_.get();
  accept_loaded_scene();
  u.scene_changed = scene_.get() != before;
  if (!scene_) return u;

  // Any change of camera, setting, size or scene: pass 0 of the new configuration.
  const tracer::RenderSettings configuration = make_request(area_width, area_height, now);
  if (!has_request_ || configuration != configuration_) {
    configuration_ = configuration;
    configuration_label_ = configuration_label(configuration_);
    accumulator_.reset();
    accumulated_ms_ = 0.0;
    reference_.pause();  // pass 0 never waits, nor shares the cores with the reference
    send(configuration_, now);
    configuration_generation_ = request_generation_;
  }

  const bool had_linear = shown_linear_current_;
  shown_linear_current_ = false;  // frame_finished sets it again for a whole frame
  if (auto frame = background_.take_finished_frame()) frame_finished(std::move(*frame), now, u);
  const bool completed_now = shown_linear_current_;
  shown_linear_current_ = shown_linear_current_ || had_linear;
  // A later pass's rows stay off screen: the mean replaces the image when the pass completes.
  if (request_.pass == 0)
    if (auto rows = background_.take_finished_rows(shown_, shown_costs_)) {
      // Rows of a frame in flight have only their bytes; the last rows of
      // the frame that completed just now are already its image.
      if (!completed_now) shown_linear_current_ = false;
      if (u.rows) {
        u.rows->y0 = std::min(u.rows->y0, rows->y0);
        u.rows->y1 = std::max(u.rows->y1, rows->y1);
        u.rows->resized |= rows->resized;
      } else {
        u.rows = rows;
      }
    }
  update_reference(now, u);
  request_next_pass(now);
  return u;
}

void ViewerSession::frame_finished(tracer::BackgroundRenderer::FinishedFrame frame, double now,
                                   Update& u) {
  u.frame_finished = true;
  if (frame.generation != request_generation_) return;  // a stale frame
  received_generation_ = frame.generation;
  if (!frame.error.empty()) {
    render_error_ = frame.error;
    return;
  }
  render_error_.clear();
  history_.push_back({frame.stats.build_ms, frame.stats.render_ms, frame.stats.cpu_ms,
                      frame.stats.cpu_utilisation(), pending_upload_ms_,
                      (now - request_time_) * 1e3});
  if (history_.size() > kHistoryFrames) history_.pop_front();
  pending_upload_ms_ = 0.0;
  if (frame.settings.pass == 0) {
    // The whole frame, in case rows of it went by while a request changed.
    shown_ = frame.image;
    shown_linear_ = frame.linear;
    shown_linear_current_ = true;
    shown_costs_ = frame.costs;
    u.rows = tracer::BackgroundRenderer::RowSpan{0, shown_.height, true};
    if (previewing_) return;
    full_frame_ms_ = frame.stats.render_ms;
    results_.add(scene_path_, view_of(frame.settings), configuration_label_, frame.stats.render_ms,
                 frame.stats.cpu_ms);
    accumulator_.reset();
    accumulator_.add(frame.linear);
    accumulated_ms_ = frame.stats.render_ms;
    accumulated_stats_ = frame.stats;
    accumulated_stats_passes_ = 1;
    add_point(shown_, accumulated_ms_);
    last_complete_ = std::move(frame);
    return;
  }
  accumulator_.add(frame.linear);
  accumulated_ms_ += frame.stats.render_ms;
  accumulated_stats_.render_ms += frame.stats.render_ms;
  accumulated_stats_.cpu_ms += frame.stats.cpu_ms;
  accumulated_stats_.rays += frame.stats.rays;
  accumulated_stats_.traversal.boxes_tested += frame.stats.traversal.boxes_tested;
  accumulated_stats_.traversal.triangles_tested += frame.stats.traversal.triangles_tested;
  ++accumulated_stats_passes_;
  accumulator_.encode(shown_);
  shown_linear_ = accumulator_.mean();
  shown_linear_current_ = true;
  u.rows = tracer::BackgroundRenderer::RowSpan{0, shown_.height, false};
  // The accumulated state as points too, at 2, 4, 8, ... passes and the last.
  const int k = accumulator_.passes();
  const bool last = (k + 1) * configuration_.spp > max_accumulated_spp;
  if ((k & (k - 1)) == 0 || last) add_point(shown_, accumulated_ms_);
}

bool ViewerSession::accumulation_pass_wanted() const {
  if (!accumulate || !current_frame_complete() || !pass_received() || !render_error_.empty())
    return false;
  const int next = accumulator_.passes();
  return next >= 1 && (next + 1) * configuration_.spp <= max_accumulated_spp;
}

bool ViewerSession::reference_behind() const {
  const bool this_view = reference_.has_view() && reference_.view() == view_of(configuration_);
  if (!this_view) return true;  // it starts when the camera rests
  if (reference_.complete() || !reference_.error().empty()) return false;
  return reference_.rendering() || reference_.passes() < accumulator_.passes();
}

void ViewerSession::request_next_pass(double now) {
  if (!accumulation_pass_wanted() || reference_behind()) return;
  tracer::RenderSettings pass = configuration_;
  pass.pass = accumulator_.passes();
  send(pass, now);
}

void ViewerSession::add_point(const tracer::Image& image, double render_ms) {
  AccuracyPoint point;
  point.configuration = configuration_label_;
  point.view = view_of(configuration_);
  point.passes = accumulator_.passes();
  point.samples_per_pixel = accumulated_spp();
  point.render_ms = render_ms;
  point.image = image;
  points_.add(std::move(point));
}

void ViewerSession::update_reference(double now, Update& u) {
  // Only while the camera rests at full resolution: moving, the view changes
  // every frame and the CPU belongs to the previews.
  const bool resting = now >= moving_until_ && !previewing_;
  if (!resting) {
    reference_.pause();
    return;
  }
  const bool new_view = reference_.update(scene_, scene_path_, configuration_);
  if (new_view) {
    points_.set_reference(reference_.view(), {}, 0, false);  // the old view's points go
    measured_reference_spp_ = 0;
  }
  // Its turn: no frame renders and no accumulation pass is due (see
  // accumulation_waits_for_reference).
  if (!frame_in_flight() && !(accumulation_pass_wanted() && !reference_behind()))
    reference_.render_next_pass();
  // A new view may come with samples already: a view that came back keeps
  // its passes, and the CLI's cache may have been read before update()
  // returned (under load it was, and the points then waited forever for a
  // version that a cached reference never changes again).
  if (!new_view && reference_.version() == reference_version_) return;
  reference_version_ = reference_.version();
  u.accuracy_changed = true;
  // Measuring every point costs a few ms each on this thread: again only
  // when the reference's samples doubled, or it is complete.
  const int spp = reference_.samples_per_pixel();
  if (spp == 0 || (spp < 2 * measured_reference_spp_ && !reference_.complete())) return;
  measured_reference_spp_ = spp;
  points_.set_reference(reference_.view(), reference_.display(), spp, reference_.complete());
}

std::string ViewerSession::screenshot_stamp() { return local_time_stamp(); }

tracer::Image ViewerSession::screenshot_image(const tracer::ToneMapping& tone) const {
  if (tone.is_default()) return screenshot_image();
  return tracer::tone_map(passes() > 1 ? shown_linear_ : last_complete_->linear, tone);
}

std::string ViewerSession::screenshot_name(const std::string& suffix,
                                           const std::string& stamp) const {
  const std::string scene = std::filesystem::path(scene_path_).stem().string();
  const std::string method = tracer::stage_label(configuration_);
  return "tracelab-" + (scene.empty() ? std::string("scene") : scene) + "-" + method + "-" + stamp +
         suffix + ".png";
}

std::string ViewerSession::results_csv_name() const {
  const std::string scene = std::filesystem::path(scene_path_).stem().string();
  return "tracelab-" + (scene.empty() ? std::string("scene") : scene) + "-results-" +
         local_time_stamp() + ".csv";
}

}  // namespace tracelab
