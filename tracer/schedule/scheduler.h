#pragma once
// How a frame's pixels are shared among threads. The shader never sees a
// thread: a scheduler only decides who renders which rectangle, and each
// rectangle is written by exactly one job, so the image cannot depend on it.
#include <functional>

namespace tracer {

struct PixelRect {
  int x0, y0;  // inclusive
  int x1, y1;  // exclusive
};

using RectJob = std::function<void(const PixelRect&)>;

class Scheduler {
 public:
  virtual ~Scheduler() = default;
  // Calls job on disjoint rectangles covering width x height; returns when all
  // are done. Rethrows the first exception a job threw (after the rest finish).
  virtual void run(int width, int height, const RectJob& job) = 0;
  virtual int threads() const = 0;
};

// The threads the machine offers; 1 if it cannot tell.
int hardware_threads();

}  // namespace tracer
