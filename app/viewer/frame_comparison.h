#pragma once
// The viewer's A/B comparison, without GL: the frame on screen (A) against B,
// the view's reference (improving while the camera rests) or a frame pinned
// earlier. Only a pair of one scene, one view and one size compares: a
// preview, a frame still rendering, a reference of another view or a pinned
// frame of another camera says why not instead. For a pair that compares it
// keeps B's pixels, the per pixel difference in false colour
// (image_difference.h) and the pair's error, recomputed only when A, B or the
// scale change.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "app/viewer/image_difference.h"
#include "app/viewer/viewer_session.h"
#include "tracer/base/name_table.h"
#include "tracer/image/image.h"
#include "tracer/image/image_error.h"
#include "tracer/render/render_settings.h"

namespace tracelab {

enum class CompareMode {
  off,         // A alone, as before
  split,       // A left of a divider, B right of it
  toggle,      // A or B, whole (Tab flips)
  difference,  // |A - B| per pixel in false colour
};
std::span<const tracer::NamedValue<CompareMode>> compare_modes();

enum class CompareSource { reference, pinned };
std::span<const tracer::NamedValue<CompareSource>> compare_sources();

// A frame kept as B: its pixels, what rendered it and the view it shows.
struct PinnedFrame {
  tracer::Image image;
  std::string label;            // "octree, 1 spp, point lights, ..." and its samples per pixel
  tracer::RenderSettings view;  // view_of the settings it was rendered with
  std::string scene_path;
  const void* scene = nullptr;  // identity only: the scene object it was rendered from
};

class FrameComparison {
 public:
  CompareMode mode = CompareMode::off;
  CompareSource source = CompareSource::reference;
  float split = 0.5f;      // the divider, as a share of the image's width from its left
  bool showing_b = false;  // toggle mode: B on screen instead of A
  DifferenceScale scale = DifferenceScale::largest;
  float fixed_scale = 0.1f;  // DifferenceScale::fixed: the difference at the ramp's top

  // Keeps the frame on screen as B; false (nothing pinned) while it is not complete.
  bool pin(const ViewerSession& session);
  void pin(PinnedFrame frame);
  void unpin();
  const std::optional<PinnedFrame>& pinned() const { return pinned_; }

  // Once per UI frame, after session.update(). Returns true when b_image()
  // or difference_colours() changed (the display uploads them again).
  bool update(const ViewerSession& session);

  // A and B are of one view and size, both there: b_image() and the rest hold them.
  bool comparable() const { return comparable_; }
  // Why the pair does not compare, for the panel ("" when it does).
  const std::string& reason() const { return reason_; }
  const std::string& a_label() const { return a_label_; }
  const std::string& b_label() const { return b_label_; }
  const tracer::Image& b_image() const { return b_image_; }
  const DifferenceImage& difference() const { return difference_; }
  const tracer::Image& difference_colours() const { return colours_; }
  float shown_scale() const { return shown_scale_; }  // the difference at the ramp's top
  const tracer::ImageError& error() const { return error_; }

 private:
  // Everything update() reads; the same key twice means nothing to do.
  struct Inputs {
    bool active = false;
    CompareSource source = CompareSource::reference;
    DifferenceScale scale = DifferenceScale::largest;
    float fixed_scale = 0.0f;
    const void* scene = nullptr;
    tracer::RenderSettings a_settings;
    bool a_complete = false;
    uint64_t a_generation = 0;
    int a_passes = 0;
    uint64_t reference_version = 0;
    uint64_t pin_serial = 0;
    bool operator==(const Inputs&) const = default;
  };
  bool recompute(const ViewerSession& session);

  std::optional<PinnedFrame> pinned_;
  uint64_t pin_serial_ = 0;
  std::optional<Inputs> inputs_;
  bool comparable_ = false;
  std::string reason_ = "comparison off";
  std::string a_label_, b_label_;
  tracer::Image b_image_;
  DifferenceImage difference_;
  tracer::Image colours_;
  float shown_scale_ = 0.0f;
  tracer::ImageError error_;
};

}  // namespace tracelab
