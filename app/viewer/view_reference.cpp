#include "app/viewer/view_reference.h"

#include <chrono>
#include <filesystem>

#include "app/io/reference_images.h"
#include "tracer/base/error.h"
#include "tracer/base/read_file.h"
#include "tracer/image/float_image.h"
#include "tracer/image/image_format.h"

namespace tracelab {

tracer::RenderSettings view_of(const tracer::RenderSettings& s) {
  const tracer::RenderSettings defaults;
  tracer::RenderSettings v = s;
  v.accel = defaults.accel;
  v.scheduler = defaults.scheduler;
  v.threads = defaults.threads;
  v.bvh_depth = defaults.bvh_depth;
  v.leaf_size = defaults.leaf_size;
  v.build = defaults.build;
  v.bounces = defaults.bounces;
  v.spp = defaults.spp;
  v.light_samples = light_model(s) == LightModel::area ? 1 : 0;
  v.offset = defaults.offset;
  v.intersector = defaults.intersector;
  v.seed = defaults.seed;
  v.pass = defaults.pass;
  v.packets = defaults.packets;
  return v;
}

ViewReference::ViewReference(int render_nice) : renderer_(render_nice) {}

const char* ViewReference::light_model() const {
  return light_model_name(tracelab::light_model(reference_));
}

int ViewReference::samples_per_pixel() const {
  return cached_ ? reference_.spp : accumulator_.passes() * kPassSpp;
}

int ViewReference::target_samples_per_pixel() const { return reference_.spp; }

bool ViewReference::complete() const {
  return scene_ && (cached_ || samples_per_pixel() >= reference_.spp);
}

bool ViewReference::update(std::shared_ptr<const tracer::Scene> scene,
                           const std::string& scene_file, const tracer::RenderSettings& settings) {
  const tracer::RenderSettings view = view_of(settings);
  const bool new_view = scene != scene_ || view != view_;
  if (new_view) {
    renderer_.stop();
    in_flight_ = false;
    error_.clear();
    ++version_;
    kept_view_back_ = swap_view(scene, view);
    scene_ = std::move(scene);
    view_ = view;
    renderer_.set_scene(scene_);
  }
  if (new_view && kept_view_back_) {
    // Its cache was looked up when it was new; the old view's lookup is moot.
    cache_lookup_ = {};
  } else if (new_view) {
    accumulator_.reset();
    cached_ = false;
    cached_image_.reset();
    reference_ = reference_settings(settings, *scene_);
    // The CLI's cache is keyed by the scene file's bytes: hashing a large
    // OBJ and reading an EXR must not stall the UI thread.
    cache_lookup_ = std::async(std::launch::async, [scene_file, reference = reference_] {
      std::optional<tracer::FloatImage> image;
      try {
        const std::string path = cached_reference_file(reference_path(scene_file, reference));
        if (!path.empty()) {
          tracer::FloatImage read = tracer::read_float_image(path);
          if (usable_reference(read, reference)) image = std::move(read);
        }
      } catch (const tracer::InputError&) {
        // An unreadable cache entry: render the reference here instead.
      }
      return image;
    });
  }
  take_cached();
  take_finished_pass();
  return new_view;
}

bool ViewReference::swap_view(const std::shared_ptr<const tracer::Scene>& scene,
                              const tracer::RenderSettings& view) {
  // Another scene's views will not come back.
  std::erase_if(kept_, [&](const KeptView& k) { return k.scene != scene; });
  std::optional<KeptView> back;
  for (auto it = kept_.begin(); it != kept_.end(); ++it)
    if (it->view == view) {
      back = std::move(*it);
      kept_.erase(it);
      break;
    }
  if (scene_ == scene && (accumulator_.passes() > 0 || cached_)) {
    kept_.push_back(
        {scene_, view_, reference_, std::move(accumulator_), cached_, std::move(cached_image_)});
    if (kept_.size() > kKeptViews) {
      const auto poorest = std::min_element(
          kept_.begin(), kept_.end(),
          [](const KeptView& a, const KeptView& b) { return a.samples() < b.samples(); });
      kept_.erase(poorest);
    }
  }
  if (!back) return false;
  reference_ = back->reference;
  accumulator_ = std::move(back->accumulator);
  cached_ = back->cached;
  cached_image_ = std::move(back->cached_image);
  return true;
}

void ViewReference::render_next_pass() {
  if (!scene_ || complete() || in_flight_ || !error_.empty()) return;
  tracer::RenderSettings pass = reference_;
  pass.spp = kPassSpp;
  pass.pass = accumulator_.passes();
  generation_ = renderer_.request(pass);
  in_flight_ = true;
}

void ViewReference::pause() {
  if (!scene_) return;
  take_cached();
  take_finished_pass();
  if (in_flight_) renderer_.stop();
  in_flight_ = false;
}

void ViewReference::reset() {
  renderer_.stop();
  in_flight_ = false;
  // A cache lookup in flight stays: the next update() replaces it before
  // take_cached() could read it.
  accumulator_.reset();
  cached_ = false;
  cached_image_.reset();
  error_.clear();
  scene_.reset();
  view_ = {};
  reference_ = {};
  kept_.clear();
  kept_view_back_ = false;
  ++version_;
}

void ViewReference::take_cached() {
  if (!cache_lookup_.valid() ||
      cache_lookup_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return;
  std::optional<tracer::FloatImage> image = cache_lookup_.get();
  if (!image) return;
  renderer_.stop();
  in_flight_ = false;
  cached_ = true;
  cached_image_ = std::move(image);
  ++version_;
}

void ViewReference::take_finished_pass() {
  auto frame = renderer_.take_finished_frame();
  if (!frame || !in_flight_ || frame->generation != generation_) return;
  in_flight_ = false;
  if (!frame->error.empty()) {
    error_ = frame->error;  // not retried: the same settings would fail again
    return;
  }
  if (cached_) return;
  accumulator_.add(frame->linear);
  ++version_;
}

const tracer::DisplayImage& ViewReference::display() const {
  if (display_version_ != version_) {
    display_ = cached_image_           ? tracer::to_display(*cached_image_)
               : accumulator_.passes() ? tracer::to_display(accumulator_.mean())
                                       : tracer::DisplayImage{};
    display_version_ = version_;
  }
  return display_;
}

}  // namespace tracelab
