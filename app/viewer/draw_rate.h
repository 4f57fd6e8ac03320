#pragma once
// How often the UI drew in the last second, measured by the window's loop
// itself (ImGui's own average assumes a steady stream of frames). The window
// draws only on a change, so the rate is counted back from the moment it is
// read, idle gaps included: after a second without a draw it is 0, not the
// rate of the last burst.
#include <deque>

namespace tracelab {

class DrawRate {
 public:
  void drew(double now_seconds);
  // Draws in the second before now_seconds.
  int in_last_second(double now_seconds);

 private:
  std::deque<double> times_;
};

}  // namespace tracelab
