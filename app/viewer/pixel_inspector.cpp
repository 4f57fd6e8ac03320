#include "app/viewer/pixel_inspector.h"

#include <chrono>
#include <new>
#include <utility>

#include "tracer/base/error.h"

namespace tracelab {

PixelInspector::~PixelInspector() {
  if (running_.valid()) running_.wait();
}

void PixelInspector::inspect(std::shared_ptr<const tracer::Scene> scene,
                             const tracer::RenderSettings& settings, int x, int y) {
  requested_ = {x, y};
  Request request{std::move(scene), settings, x, y};
  if (running_.valid())
    pending_ = std::move(request);
  else
    start(std::move(request));
}

void PixelInspector::start(Request request) {
  running_ = std::async(std::launch::async, [r = std::move(request)] {
    return tracer::inspect_pixel(r.scene, r.settings, r.x, r.y);
  });
}

void PixelInspector::clear() {
  pending_.reset();
  requested_.reset();
  result_.reset();
  error_.clear();
  ++version_;
}

bool PixelInspector::update() {
  if (!running_.valid() || running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return false;
  bool changed = false;
  try {
    tracer::PixelInspection inspection = running_.get();
    // A cleared or superseded request's answer is not shown.
    if (!pending_ && requested_ == std::pair{inspection.x, inspection.y}) {
      result_ = std::move(inspection);
      error_.clear();
      changed = true;
    }
  } catch (const tracer::InputError& e) {
    if (!pending_ && requested_) {
      result_.reset();
      error_ = e.what();
      changed = true;
    }
  } catch (const std::bad_alloc&) {
    if (!pending_ && requested_) {
      result_.reset();
      error_ = "out of memory";
      changed = true;
    }
  }
  if (pending_) {
    start(std::move(*pending_));
    pending_.reset();
  }
  if (changed) ++version_;
  return changed;
}

void PixelInspector::wait() {
  while (busy()) {
    running_.wait();
    update();
  }
}

}  // namespace tracelab
