#include "app/viewer/draw_rate.h"

namespace tracelab {

void DrawRate::drew(double now) {
  times_.push_back(now);
  in_last_second(now);
}

int DrawRate::in_last_second(double now) {
  while (!times_.empty() && times_.front() <= now - 1.0) times_.pop_front();
  return int(times_.size());
}

}  // namespace tracelab
