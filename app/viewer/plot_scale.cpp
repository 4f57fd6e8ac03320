#include "app/viewer/plot_scale.h"

#include <algorithm>
#include <vector>

namespace tracelab {
namespace {

constexpr float kHeadroom = 1.1f;  // the top line stays off the highest point
// The slowest frame up to this many times the 95th percentile: plot it all.
constexpr float kOutlierFactor = 2.0f;
// Fewer frames than this have no 95th percentile to speak of: plot them all.
constexpr size_t kRobustMinFrames = 20;

}  // namespace

PlotScale robust_plot_scale(std::span<const float> values) {
  PlotScale scale;
  if (values.empty()) return scale;
  std::vector<float> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  scale.slowest = sorted.back();
  const float p95 = sorted[(sorted.size() - 1) * 95 / 100];
  if (values.size() >= kRobustMinFrames && scale.slowest > kOutlierFactor * p95 && p95 > 0.0f) {
    scale.robust = true;
    scale.top = p95 * kHeadroom;
  } else {
    scale.top = scale.slowest * kHeadroom;
  }
  scale.top = std::max(scale.top, 1e-3f);
  scale.clipped =
      int(std::count_if(values.begin(), values.end(), [&](float v) { return v > scale.top; }));
  return scale;
}

}  // namespace tracelab
