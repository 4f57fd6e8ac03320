#include "app/bench/recorded_rays.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "tracer/image/image.h"

namespace tracelab {
namespace {

// What one render thread recorded: its calls in the order it made them, cut
// into the rectangle rows it finished (row indices into its own lists).
struct ThreadRecord {
  std::array<RecordedCalls, kRayUses> uses;
  std::vector<RecordedRow> rows;
  std::array<size_t, kRayUses> row_start{};  // the calls of the row under way start here

  void add(RayUse use, const tracer::Ray* rays, int count, bool packet) {
    RecordedCalls& calls = uses[size_t(use)];
    calls.calls.push_back({calls.rays.size(), uint8_t(count), packet});
    calls.rays.insert(calls.rays.end(), rays, rays + count);
  }
  void end_row(const tracer::PixelRect& rect) {
    RecordedRow row;
    row.x0 = rect.x0;
    row.x1 = rect.x1;
    row.y = rect.y0;
    row.first_call = row_start;
    for (int u = 0; u < kRayUses; ++u) row.end_call[u] = uses[u].calls.size();
    rows.push_back(row);
    row_start = row.end_call;
  }
};

// Forwards every call to a structure and keeps it in the calling thread's
// record. The frame's path asks traces_packets() and traces_shadow_packets()
// of the recorder, so it groups its rays as it would for the inner structure.
class RecordingAccel final : public tracer::Accel {
 public:
  RecordingAccel(const tracer::Accel& inner, glm::vec3 eye) : inner_(inner), eye_(eye) {}

  tracer::Hit closest_hit(const tracer::Ray& ray, tracer::TraversalCounters& c) const override {
    mine().add(ray.origin == eye_ ? RayUse::primary : RayUse::secondary, &ray, 1, false);
    return inner_.closest_hit(ray, c);
  }
  bool occluded(const tracer::Ray& ray, tracer::TraversalCounters& c) const override {
    mine().add(RayUse::shadow, &ray, 1, false);
    return inner_.occluded(ray, c);
  }
  void closest_hit_packet(const tracer::RayPacket& packet, tracer::Hit* hits,
                          tracer::TraversalCounters& c) const override {
    const bool primary = std::all_of(packet.rays, packet.rays + packet.count,
                                     [&](const tracer::Ray& ray) { return ray.origin == eye_; });
    mine().add(primary ? RayUse::primary : RayUse::secondary, packet.rays, packet.count, true);
    inner_.closest_hit_packet(packet, hits, c);
  }
  uint32_t occluded_packet(const tracer::RayPacket& packet,
                           tracer::TraversalCounters& c) const override {
    mine().add(RayUse::shadow, packet.rays, packet.count, true);
    return inner_.occluded_packet(packet, c);
  }
  bool traces_packets() const override { return inner_.traces_packets(); }
  bool traces_shadow_packets() const override { return inner_.traces_shadow_packets(); }
  tracer::AccelStats stats() const override { return inner_.stats(); }

  // On the worker thread that finished the row (RenderControl::on_row_done).
  void end_row(const tracer::PixelRect& row) const { mine().end_row(row); }

  // Every thread's rows in image order. Call after the frame.
  RecordedRays merged() const {
    struct Source {
      const ThreadRecord* thread;
      const RecordedRow* row;
    };
    std::vector<Source> sources;
    for (const auto& thread : threads_) {
      for (int u = 0; u < kRayUses; ++u)
        if (thread->row_start[u] != thread->uses[u].calls.size())
          throw std::logic_error("recorded rays: calls after the last finished row");
      for (const RecordedRow& row : thread->rows) sources.push_back({thread.get(), &row});
    }
    std::sort(sources.begin(), sources.end(), [](const Source& a, const Source& b) {
      return a.row->y != b.row->y ? a.row->y < b.row->y : a.row->x0 < b.row->x0;
    });
    RecordedRays out;
    for (const Source& source : sources) {
      RecordedRow row = *source.row;
      for (int u = 0; u < kRayUses; ++u) {
        const RecordedCalls& from = source.thread->uses[u];
        RecordedCalls& to = out.uses[u];
        const size_t first = to.calls.size();
        for (size_t i = source.row->first_call[u]; i < source.row->end_call[u]; ++i) {
          RayCall call = from.calls[i];
          const auto rays = from.rays.begin() + std::ptrdiff_t(call.first);
          call.first = to.rays.size();
          to.rays.insert(to.rays.end(), rays, rays + call.count);
          to.calls.push_back(call);
        }
        row.first_call[u] = first;
        row.end_call[u] = to.calls.size();
      }
      out.rows.push_back(row);
    }
    return out;
  }

 private:
  // This thread's record, made on its first call. The thread-local cache is
  // keyed by the recorder's serial number, not its address, which a later
  // recorder may reuse.
  ThreadRecord& mine() const {
    thread_local uint64_t cached_serial = 0;
    thread_local ThreadRecord* cached = nullptr;
    if (cached_serial != serial_) {
      const std::lock_guard lock(mutex_);
      threads_.push_back(std::make_unique<ThreadRecord>());
      cached = threads_.back().get();
      cached_serial = serial_;
    }
    return *cached;
  }

  static inline std::atomic<uint64_t> next_serial_{1};
  const tracer::Accel& inner_;
  glm::vec3 eye_;
  uint64_t serial_ = next_serial_.fetch_add(1);
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<ThreadRecord>> threads_;
};

}  // namespace

const RecordedRow* RecordedRays::row(int x0, int y) const {
  const auto it = std::lower_bound(rows.begin(), rows.end(), std::pair(y, x0),
                                   [](const RecordedRow& row, const std::pair<int, int>& key) {
                                     return std::pair(row.y, row.x0) < key;
                                   });
  return it != rows.end() && it->y == y && it->x0 == x0 ? &*it : nullptr;
}

RecordedRays record_frame(tracer::Renderer& renderer, const tracer::RenderSettings& settings,
                          tracer::FloatImage* linear) {
  renderer.prepare(settings);
  const RecordingAccel recorder(renderer.accelerator(), renderer.camera_for(settings).eye);
  tracer::RenderControl control;
  control.on_row_done = [&recorder](const tracer::PixelRect& row) { recorder.end_row(row); };
  tracer::Image image;
  const tracer::FrameStats frame =
      renderer.render_through(recorder, settings, image, &control, linear);
  RecordedRays rays = recorder.merged();
  rays.frame = frame;
  return rays;
}

}  // namespace tracelab
