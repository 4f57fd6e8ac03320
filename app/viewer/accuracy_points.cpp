#include "app/viewer/accuracy_points.h"

#include <algorithm>
#include <cstdio>

#include "tracer/geometry/ray_offset.h"
#include "tracer/render/stage_table.h"

namespace tracelab {

std::string configuration_label(const tracer::RenderSettings& s) {
  const std::string method = tracer::stage_label(s);
  char lights[32];
  if (s.light_samples > 0)
    std::snprintf(lights, sizeof lights, "%d light samples", s.light_samples);
  else
    std::snprintf(lights, sizeof lights, "point lights");
  char label[160];
  std::snprintf(label, sizeof label, "%s, %d spp, %s, %s, depth %d", method.c_str(), s.spp, lights,
                s.offset == tracer::OffsetMethod::robust ? "robust" : "epsilon", s.bounces);
  return label;
}

void AccuracyPoints::measure(AccuracyPoint& point) const {
  if (reference_.rgb.empty() || point.view != view_ || point.image.width != reference_.width ||
      point.image.height != reference_.height)
    return;
  point.error = tracer::measure_error(tracer::to_display(point.image), reference_);
  point.reference_spp = reference_spp_;
  if (complete_) point.image = {};  // the reference will not change: the image is not needed
}

void AccuracyPoints::add(AccuracyPoint point) {
  measure(point);
  // A moving camera makes a new view every frame: keep only the last one of
  // those beside the reference's view, the others aside.
  keep_aside(point.view, view_);
  for (AccuracyPoint& old : points_)
    if (old.configuration == point.configuration && old.passes == point.passes &&
        old.view == point.view) {
      point.render_ms = std::min(point.render_ms, old.render_ms);
      old = std::move(point);
      return;
    }
  points_.push_back(std::move(point));
  if (points_.size() > kMaxPoints) points_.erase(points_.begin());
}

void AccuracyPoints::set_reference(const tracer::RenderSettings& view,
                                   const tracer::DisplayImage& reference, int reference_spp,
                                   bool complete) {
  view_ = view;
  reference_ = reference;
  reference_spp_ = reference_spp;
  complete_ = complete;
  keep_aside(view_, view_);
  // The points kept for this view come back (their errors were measured
  // against this view's reference, which ViewReference kept too).
  for (AccuracyPoint& point : kept_)
    if (point.view == view_) points_.push_back(std::move(point));
  std::erase_if(kept_, [&](const AccuracyPoint& p) { return p.view == view_; });
  while (points_.size() > kMaxPoints) points_.erase(points_.begin());
  for (AccuracyPoint& point : points_)
    if (!point.image.rgba.empty()) measure(point);
}

void AccuracyPoints::keep_aside(const tracer::RenderSettings& view,
                                const tracer::RenderSettings& other) {
  for (AccuracyPoint& point : points_)
    if (point.view != view && point.view != other) kept_.push_back(std::move(point));
  std::erase_if(points_, [&](const AccuracyPoint& p) { return p.view != view && p.view != other; });
  trim_kept();
}

void AccuracyPoints::trim_kept() {
  const auto views = [&] {
    std::vector<const tracer::RenderSettings*> distinct;
    for (const AccuracyPoint& p : kept_)
      if (std::none_of(distinct.begin(), distinct.end(), [&](auto* v) { return *v == p.view; }))
        distinct.push_back(&p.view);
    return distinct;
  };
  for (auto distinct = views(); distinct.size() > kKeptViews || kept_.size() > kMaxPoints;
       distinct = views()) {
    // The view measured against the poorest reference (0: not measured),
    // the oldest of equals.
    const tracer::RenderSettings* poorest = nullptr;
    int poorest_spp = 0;
    for (const tracer::RenderSettings* v : distinct) {
      int spp = 0;
      for (const AccuracyPoint& p : kept_)
        if (p.view == *v && p.error) spp = std::max(spp, p.reference_spp);
      if (!poorest || spp < poorest_spp) {
        poorest = v;
        poorest_spp = spp;
      }
    }
    const tracer::RenderSettings gone = *poorest;
    std::erase_if(kept_, [&](const AccuracyPoint& p) { return p.view == gone; });
  }
}

void AccuracyPoints::clear() {
  points_.clear();
  kept_.clear();
  reference_ = {};
  reference_spp_ = 0;
  complete_ = false;
}

std::vector<size_t> AccuracyPoints::pareto_front() const {
  std::vector<size_t> order;
  for (size_t i = 0; i < points_.size(); ++i)
    if (points_[i].error) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (points_[a].render_ms != points_[b].render_ms)
      return points_[a].render_ms < points_[b].render_ms;
    return points_[a].error->rmse < points_[b].error->rmse;
  });
  std::vector<size_t> front;
  for (size_t i : order)
    if (front.empty() || points_[i].error->rmse < points_[front.back()].error->rmse)
      front.push_back(i);
  return front;
}

}  // namespace tracelab
