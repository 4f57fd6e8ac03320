#pragma once
// The frame-time plot's vertical scale, robust to outliers: one 249 s frame
// among 300 of 40 ms must not flatten the other 299 to the floor. The scale
// is the 95th percentile (with a little headroom) when the slowest frame is
// well above it; the frames above the scale are clipped, and the plot marks
// them.
#include <span>

namespace tracelab {

struct PlotScale {
  float top = 1.0f;  // the value at the plot's top edge
  int clipped = 0;   // values above top
  float slowest = 0.0f;
  bool robust = false;  // top is the 95th percentile's, not the slowest's
};

PlotScale robust_plot_scale(std::span<const float> values);

}  // namespace tracelab
