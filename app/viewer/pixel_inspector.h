#pragma once
// The viewer's pixel inspector: tracer::inspect_pixel (what `tracelab
// inspect` prints) on a thread of its own, since re-tracing a pixel's rays
// through every structure builds each of them, and flat alone tests every
// triangle per ray. The last request wins: one asked for while another runs
// starts when that one finishes, and the one in between is dropped.
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "tracer/render/pixel_inspection.h"
#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracelab {

class PixelInspector {
 public:
  PixelInspector() = default;
  ~PixelInspector();  // waits for an inspection still running
  PixelInspector(const PixelInspector&) = delete;
  PixelInspector& operator=(const PixelInspector&) = delete;

  // Pixel (x, y) of a frame with these settings, from its top-left corner.
  void inspect(std::shared_ptr<const tracer::Scene> scene, const tracer::RenderSettings& settings,
               int x, int y);
  // Forgets the result (and drops a request that has not started).
  void clear();
  // Takes a finished inspection; true when result() or error() changed.
  bool update();
  // Blocks until nothing runs or waits (tests and scripted runs).
  void wait();

  bool busy() const { return running_.valid() || pending_.has_value(); }
  // The pixel asked for last, whether or not its inspection has finished.
  std::optional<std::pair<int, int>> requested() const { return requested_; }
  const std::optional<tracer::PixelInspection>& result() const { return result_; }
  const std::string& error() const { return error_; }
  uint64_t version() const { return version_; }  // grows whenever result() or error() changes

 private:
  struct Request {
    std::shared_ptr<const tracer::Scene> scene;
    tracer::RenderSettings settings;
    int x = 0, y = 0;
  };
  void start(Request request);

  std::future<tracer::PixelInspection> running_;
  std::optional<Request> pending_;
  std::optional<std::pair<int, int>> requested_;
  std::optional<tracer::PixelInspection> result_;
  std::string error_;
  uint64_t version_ = 0;
};

}  // namespace tracelab
