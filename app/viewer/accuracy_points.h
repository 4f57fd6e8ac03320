#pragma once
// The points of the panel's speed vs accuracy chart: each finished frame of
// a configuration (and its accumulated passes at 2, 4, 8, ... passes) with
// its render time and its error against the view's reference. The reference
// improves while the camera rests, so each point keeps its image until the
// reference is complete and is measured again when a better one arrives.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tracer/image/image.h"
#include "tracer/image/image_error.h"
#include "tracer/render/render_settings.h"

namespace tracelab {

struct AccuracyPoint {
  std::string configuration;    // what rendered it, passes aside (configuration_label)
  tracer::RenderSettings view;  // view_of its settings: the reference it needs
  int passes = 1;
  int samples_per_pixel = 1;  // spp x passes
  double render_ms = 0.0;     // summed over its passes; the fastest run of a repeated frame
  tracer::Image image;        // what the viewer showed; dropped once measured for good
  std::optional<tracer::ImageError> error;
  int reference_spp = 0;  // the reference's samples per pixel when measured
};

// "wide, 1 spp, point lights, epsilon, depth 5": the stage (or its pair) and
// the knobs that trade accuracy for speed.
std::string configuration_label(const tracer::RenderSettings& settings);

class AccuracyPoints {
 public:
  // About 2.8 MB of image per point at the viewer's 890x800, while the
  // reference is still improving.
  static constexpr size_t kMaxPoints = 24;

  // Views besides the reference's whose points are kept aside (up to
  // kMaxPoints of them in all) for when the camera or the window's size
  // comes back: resizing the window and back finds the chart again. Past
  // this, the view measured against the poorest reference goes first, so
  // the transient sizes of a resize drag go before a view that was measured.
  static constexpr size_t kKeptViews = 3;

  // A point of the same configuration, passes and view replaces the old one
  // (keeping the faster time); past kMaxPoints the oldest goes; points of
  // views other than this one's and the reference's are kept aside.
  void add(AccuracyPoint point);
  // The reference for `view` improved (samples per pixel, complete: it will
  // not improve again): every point of that view is measured again, points
  // of another view are kept aside, and the points kept for this view come
  // back.
  void set_reference(const tracer::RenderSettings& view, const tracer::DisplayImage& reference,
                     int reference_spp, bool complete);
  void clear();

  // The points of the reference's view, and of the last view added.
  const std::vector<AccuracyPoint>& points() const { return points_; }
  // Kept aside, for views that may come back.
  const std::vector<AccuracyPoint>& kept_points() const { return kept_; }
  int reference_spp() const { return reference_spp_; }
  // The measured points no faster point beats in error, fastest first.
  std::vector<size_t> pareto_front() const;

 private:
  void measure(AccuracyPoint& point) const;
  // Moves the points of views other than these two into kept_.
  void keep_aside(const tracer::RenderSettings& view, const tracer::RenderSettings& other);
  void trim_kept();

  std::vector<AccuracyPoint> points_;
  std::vector<AccuracyPoint> kept_;  // other recent views' points, oldest first
  tracer::RenderSettings view_;
  tracer::DisplayImage reference_;  // empty: no reference yet
  int reference_spp_ = 0;
  bool complete_ = false;
};

}  // namespace tracelab
