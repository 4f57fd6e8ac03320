#include "app/viewer/frame_comparison.h"

#include <cmath>

namespace tracelab {
namespace {

// The configuration's label (its spp per pass) and, once accumulated, the passes.
std::string frame_label(const ViewerSession& session) {
  if (session.passes() <= 1) return session.configuration();
  return session.configuration() + ", " + std::to_string(session.passes()) +
         " passes = " + std::to_string(session.accumulated_spp()) + " spp";
}

// What differs between the view B was made for and A's, in words.
std::string view_change(const PinnedFrame& b, const void* scene, const tracer::RenderSettings& a) {
  if (b.scene != scene) return "another scene (" + b.scene_path + ")";
  if (b.view.width != a.width || b.view.height != a.height)
    return "another size (" + std::to_string(b.view.width) + "x" + std::to_string(b.view.height) +
           ", A is " + std::to_string(a.width) + "x" + std::to_string(a.height) + ")";
  if (b.view.camera != a.camera || b.view.vertical_fov_degrees != a.vertical_fov_degrees)
    return "another camera";
  return "other lights or shading settings";
}

// As tracer::encode_channel rounds, so a reference the CLI saved as PNG has these bytes.
uint8_t to_byte(float display_value) {
  return uint8_t(std::fmin(std::fmax(display_value, 0.0f), 1.0f) * 255.0f + 0.5f);
}

tracer::Image to_bytes(const tracer::DisplayImage& image) {
  tracer::Image bytes(image.width, image.height);
  for (size_t p = 0; p < size_t(image.width) * size_t(image.height); ++p) {
    for (size_t c = 0; c < 3; ++c) bytes.rgba[p * 4 + c] = to_byte(image.rgb[p * 3 + c]);
    bytes.rgba[p * 4 + 3] = 255;
  }
  return bytes;
}

}  // namespace

std::span<const tracer::NamedValue<CompareMode>> compare_modes() {
  static constexpr tracer::NamedValue<CompareMode> kRows[] = {
      {CompareMode::off, "off", "the frame alone"},
      {CompareMode::split, "split", "A left of the divider, B right of it (drag the divider)"},
      {CompareMode::toggle, "toggle", "A or B, whole; Tab flips"},
      {CompareMode::difference, "difference",
       "per pixel, the largest channel difference |A - B| in false colour"},
  };
  return kRows;
}

std::span<const tracer::NamedValue<CompareSource>> compare_sources() {
  static constexpr tracer::NamedValue<CompareSource> kRows[] = {
      {CompareSource::reference, "reference",
       "the view's reference (improves while the camera rests)"},
      {CompareSource::pinned, "pinned", "a frame kept with the pin button"},
  };
  return kRows;
}

bool FrameComparison::pin(const ViewerSession& session) {
  if (!session.current_frame_complete()) return false;
  PinnedFrame frame;
  frame.image = session.shown_image();
  frame.label = frame_label(session);
  frame.view = view_of(session.request());
  frame.scene_path = session.scene_path();
  frame.scene = session.scene();
  pin(std::move(frame));
  return true;
}

void FrameComparison::pin(PinnedFrame frame) {
  pinned_ = std::move(frame);
  ++pin_serial_;
}

void FrameComparison::unpin() {
  pinned_.reset();
  ++pin_serial_;
}

bool FrameComparison::update(const ViewerSession& session) {
  Inputs now;
  now.active = mode != CompareMode::off;
  now.source = source;
  now.scale = scale;
  now.fixed_scale = scale == DifferenceScale::fixed ? fixed_scale : 0.0f;
  now.scene = session.scene();
  now.a_settings = session.request();
  now.a_complete = session.current_frame_complete();
  now.a_generation = session.last_complete() ? session.last_complete()->generation : 0;
  now.a_passes = session.passes();
  now.reference_version = session.reference().version();
  now.pin_serial = pin_serial_;
  if (inputs_ && *inputs_ == now) return false;
  inputs_ = now;
  return recompute(session);
}

bool FrameComparison::recompute(const ViewerSession& session) {
  const bool was_comparable = comparable_;
  comparable_ = false;
  reason_.clear();
  b_label_.clear();
  a_label_ = frame_label(session);
  const tracer::RenderSettings a_view = view_of(session.request());
  tracer::DisplayImage b;
  if (mode == CompareMode::off) {
    reason_ = "comparison off";
  } else if (!session.current_frame_complete()) {
    reason_ = session.previewing() ? "A is a preview: it compares once the camera rests"
                                   : "A is rendering: it compares once complete";
  } else if (source == CompareSource::reference) {
    const ViewReference& reference = session.reference();
    if (!reference.error().empty())
      reason_ = "no reference: " + reference.error();
    else if (!reference.has_view() || reference.view() != a_view)
      reason_ = "the reference is of another view: it starts again while the camera rests";
    else if (reference.samples_per_pixel() == 0)
      reason_ = "the reference has no pass yet";
    else {
      b = reference.display();
      b_label_ = "reference (" + std::to_string(reference.samples_per_pixel()) + " spp" +
                 (reference.complete() ? ", complete)" : ", improving)");
    }
  } else if (!pinned_) {
    reason_ = "nothing pinned: press \"pin A as B\" first";
  } else if (pinned_->scene != session.scene() || pinned_->view != a_view) {
    reason_ = "not comparable: B was pinned from " + view_change(*pinned_, session.scene(), a_view);
    b_label_ = pinned_->label;
  } else {
    b = tracer::to_display(pinned_->image);
    b_label_ = "pinned: " + pinned_->label;
  }
  const tracer::Image& a_image = session.shown_image();
  if (reason_.empty() && (b.width != a_image.width || b.height != a_image.height))
    reason_ = "B is " + std::to_string(b.width) + "x" + std::to_string(b.height) + ", A " +
              std::to_string(a_image.width) + "x" + std::to_string(a_image.height);
  if (!reason_.empty()) {
    b_image_ = {};
    difference_ = {};
    colours_ = {};
    error_ = {};
    return was_comparable;
  }
  const tracer::DisplayImage a = tracer::to_display(a_image);
  difference_ = difference_image(a, b);
  shown_scale_ = difference_scale(difference_, scale, fixed_scale);
  colours_ = false_colour(difference_, shown_scale_);
  error_ = tracer::measure_error(a, b);
  b_image_ = source == CompareSource::pinned ? pinned_->image : to_bytes(b);
  comparable_ = true;
  return true;
}

}  // namespace tracelab
