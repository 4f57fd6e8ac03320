#include "tracer/geometry/quantised_box_lanes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tracer {

namespace {

// The least exponent field whose scale spreads 255 steps over `extent`
// (computed in double: hi - lo of two floats may overflow a float). The
// field stays in 1..254, a normal scale, so the steps are exact.
uint8_t scale_exponent_for(double extent) {
  int exponent = -126;
  if (extent > 0.0) exponent = std::max(-126, int(std::ceil(std::log2(extent / 255.0))));
  while (exponent > -126 && std::ldexp(255.0, exponent - 1) >= extent) --exponent;
  while (std::ldexp(255.0, exponent) < extent) ++exponent;
  return uint8_t(exponent + 127);
}

}  // namespace

template <int Width>
void QuantisedBoxLanes<Width>::set(const Aabb* boxes, int count) {
  *this = QuantisedBoxLanes();
  if (count <= 0) return;
  if (count > Width) throw std::logic_error("QuantisedBoxLanes: more boxes than lanes");
  used = uint8_t((1u << count) - 1u);
  for (int axis = 0; axis < 3; ++axis) {
    float least = boxes[0].lo[axis];
    float most = boxes[0].hi[axis];
    for (int lane = 1; lane < count; ++lane) {
      least = std::min(least, boxes[lane].lo[axis]);
      most = std::max(most, boxes[lane].hi[axis]);
    }
    if (!std::isfinite(least) || !std::isfinite(most) || !(least <= most))
      throw std::logic_error("QuantisedBoxLanes: a box that is not finite or is empty");
    origin[axis] = least;
    scale_exponent[axis] = scale_exponent_for(double(most) - double(least));
    const double step = double(scale(axis));
    for (int lane = 0; lane < count; ++lane) {
      const double below = std::floor((double(boxes[lane].lo[axis]) - double(least)) / step);
      const double above = std::ceil((double(boxes[lane].hi[axis]) - double(least)) / step);
      lo[axis][lane] = uint8_t(std::clamp(below, 0.0, 255.0));
      hi[axis][lane] = uint8_t(std::clamp(above, 0.0, 255.0));
      // The check, with the traversal's arithmetic: byte 0 is the origin,
      // at most any lo, and byte 255 is at least the greatest hi (the scale
      // spans the extent, and rounding to nearest keeps that order).
      while (lo[axis][lane] > 0 && lo_plane(axis, lane) > boxes[lane].lo[axis]) --lo[axis][lane];
      while (hi[axis][lane] < 255 && hi_plane(axis, lane) < boxes[lane].hi[axis]) ++hi[axis][lane];
      if (!(lo_plane(axis, lane) <= boxes[lane].lo[axis] &&
            hi_plane(axis, lane) >= boxes[lane].hi[axis]))
        throw std::logic_error("QuantisedBoxLanes: a dequantised box misses its float box");
    }
  }
}

template struct QuantisedBoxLanes<4>;
template struct QuantisedBoxLanes<8>;

}  // namespace tracer
