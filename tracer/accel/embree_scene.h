#pragma once
// Intel Embree 3 (Wald et al., "Embree: A Kernel Framework for Efficient CPU
// Ray Tracing", SIGGRAPH 2014; the Embree 3 API reference) behind tracelab's
// Accel interface: rtcIntersect1 for closest hits, rtcOccluded1 for
// shadow rays, rtcIntersect8 for primary-ray packets, so the bench compares
// tracelab's structures with Embree on the same rays and the same shading.
//
// Not bit-exact: Embree has its own triangle test (and its own rounding, and
// hits at t >= t_min rather than t > t_min), so its images differ from the
// sequential stage's in a few pixels. The stage table marks it `exact =
// false`; the parity tests check its hit ids against the flat list's instead.
// Built only when CMake finds Embree 3 (TRACELAB_HAS_EMBREE).
#include <atomic>
#include <cstdint>
#include <vector>

#include "tracer/accel/accel.h"
#include "tracer/accel/intersector.h"
#include "tracer/scene/scene.h"

namespace tracer {

class EmbreeScene final : public Accel {
 public:
  // watertight: Embree's robust mode (RTC_SCENE_FLAG_ROBUST), its own
  // watertight test; Moller-Trumbore: its default, faster mode.
  explicit EmbreeScene(const Scene& scene, Intersector intersector = Intersector::moller_trumbore);
  ~EmbreeScene() override;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  Hit closest_hit(const Ray& ray, TraversalCounters& counters) const override;
  bool occluded(const Ray& ray, TraversalCounters& counters) const override;
  void closest_hit_packet(const RayPacket& packet, Hit* hits,
                          TraversalCounters& counters) const override;
  bool traces_packets() const override { return true; }
  // rtcOccluded8, as the wide kernel groups a block's shadow rays.
  uint32_t occluded_packet(const RayPacket& packet, TraversalCounters& counters) const override;
  bool traces_shadow_packets() const override { return true; }
  // nodes and depth are Embree's own business: only bytes (what Embree
  // allocated, from its memory monitor) is reported.
  AccelStats stats() const override;

 private:
  struct Handles;  // RTCDevice and RTCScene, kept out of this header
  Handles* handles_ = nullptr;
  std::vector<uint32_t> triangle_ids_;  // Embree's primID -> tracelab's triangle id
  std::atomic<long long> allocated_bytes_{0};
  static bool monitor_memory(void* self, ssize_t bytes, bool post);
};

}  // namespace tracer
