#pragma once
// The benches' wall clock: milliseconds on the steady clock.
#include <chrono>

namespace tracelab {

inline double now_ms() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace tracelab
