#pragma once
// Which rows of a frame each rank renders: bands of kBandRows rows, dealt
// round-robin (band b to rank b mod ranks). Fine bands interleaved balance
// a frame whose cost varies from top to bottom (a floor of water under an
// empty ceiling) with no hand-out at all, and every rank knows its share
// from the frame's size alone.
#include <algorithm>

#include "tracer/schedule/scheduler.h"

namespace tracelab {

// Even, so a band starts where one process's 4x2 packets would.
inline constexpr int kBandRows = 4;

inline int band_count(int height) { return (height + kBandRows - 1) / kBandRows; }
inline int band_owner(int band, int ranks) { return band % ranks; }
inline tracer::PixelRect band_rect(int band, int width, int height) {
  return {0, band * kBandRows, width, std::min(height, (band + 1) * kBandRows)};
}

}  // namespace tracelab
