#include "tracer/accel/embree_scene.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <string>

#include "tracer/base/error.h"
#include "tracer/scene/distinct_triangles.h"

namespace tracer {

struct EmbreeScene::Handles {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
};

bool EmbreeScene::monitor_memory(void* self, ssize_t bytes, bool) {
  static_cast<EmbreeScene*>(self)->allocated_bytes_.fetch_add(bytes, std::memory_order_relaxed);
  return true;
}

EmbreeScene::EmbreeScene(const Scene& scene, Intersector intersector) : handles_(new Handles) {
  handles_->device = rtcNewDevice(nullptr);
  if (!handles_->device)
    throw RenderError("embree: rtcNewDevice failed (error " +
                      std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceMemoryMonitorFunction(handles_->device, monitor_memory, this);
  handles_->scene = rtcNewScene(handles_->device);
  if (intersector == Intersector::watertight)
    rtcSetSceneFlags(handles_->scene, RTC_SCENE_FLAG_ROBUST);
  // Triangles with a non-finite corner and exact copies are left out, as
  // tracelab's builders do (distinct_triangles.h).
  const auto finite = [](const glm::vec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  };
  for (uint32_t id : distinct_triangles(scene))
    if (finite(scene.vertex(id, 0)) && finite(scene.vertex(id, 1)) && finite(scene.vertex(id, 2)))
      triangle_ids_.push_back(id);
  if (!triangle_ids_.empty()) {
    RTCGeometry geometry = rtcNewGeometry(handles_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Three vertices per triangle (no sharing): the corners are the scene's
    // own floats, so both tracers see the same triangles.
    const size_t n = triangle_ids_.size();
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
    auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), n));
    for (size_t i = 0; i < n; ++i)
      for (int corner = 0; corner < 3; ++corner) {
        const glm::vec3 p = scene.vertex(triangle_ids_[i], corner);
        float* out = vertices + (3 * i + size_t(corner)) * 3;
        out[0] = p.x;
        out[1] = p.y;
        out[2] = p.z;
        indices[3 * i + size_t(corner)] = uint32_t(3 * i + size_t(corner));
      }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(handles_->scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(handles_->scene);
  if (rtcGetDeviceError(handles_->device) != RTC_ERROR_NONE)
    throw RenderError("embree: scene build failed");
}

EmbreeScene::~EmbreeScene() {
  if (handles_->scene) rtcReleaseScene(handles_->scene);
  if (handles_->device) rtcReleaseDevice(handles_->device);
  delete handles_;
}

namespace {

// What Embree's own ray.valid() asserts: origin and direction within
// +-1.844e18 (its FLT_LARGE), 0 <= t_min <= t_max. Anything else is no hit,
// not an abort.
bool embree_accepts(const Ray& ray, float t_max) {
  constexpr float kLarge = 1.8e18f;
  for (int axis = 0; axis < 3; ++axis)
    if (!(std::fabs(ray.origin[axis]) < kLarge && std::fabs(ray.direction[axis]) < kLarge))
      return false;
  return ray.t_min >= 0.0f && ray.t_min <= t_max;
}

}  // namespace

Hit EmbreeScene::closest_hit(const Ray& ray, TraversalCounters&) const {
  if (!embree_accepts(ray, kInfinity)) return {};

  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query;
  query.ray.org_x = ray.origin.x;
  query.ray.org_y = ray.origin.y;
  query.ray.org_z = ray.origin.z;
  query.ray.tnear = ray.t_min;
  query.ray.dir_x = ray.direction.x;
  query.ray.dir_y = ray.direction.y;
  query.ray.dir_z = ray.direction.z;
  query.ray.time = 0.0f;
  query.ray.tfar = kInfinity;
  query.ray.mask = ~0u;
  query.ray.id = 0;
  query.ray.flags = 0;
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(handles_->scene, &context, &query);
  Hit hit;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  // Embree's u and v weigh vertices 1 and 2, as tracelab's do.
  return {query.ray.tfar, triangle_ids_[query.hit.primID], query.hit.u, query.hit.v};
}

bool EmbreeScene::occluded(const Ray& ray, TraversalCounters&) const {
  if (!embree_accepts(ray, ray.t_max)) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay query;
  query.org_x = ray.origin.x;
  query.org_y = ray.origin.y;
  query.org_z = ray.origin.z;
  query.tnear = ray.t_min;
  query.dir_x = ray.direction.x;
  query.dir_y = ray.direction.y;
  query.dir_z = ray.direction.z;
  query.time = 0.0f;
  query.tfar = ray.t_max;
  query.mask = ~0u;
  query.id = 0;
  query.flags = 0;
  rtcOccluded1(handles_->scene, &context, &query);
  return query.tfar == -kInfinity;  // Embree's mark for "something was hit"
}

void EmbreeScene::closest_hit_packet(const RayPacket& packet, Hit* hits,
                                     TraversalCounters& counters) const {
  for (int i = 0; i < packet.count; ++i)
    if (!embree_accepts(packet.rays[i], kInfinity))
      return Accel::closest_hit_packet(packet, hits, counters);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // camera rays of one 4x2 block
  alignas(32) int valid[8];
  RTCRayHit8 query;
  for (int lane = 0; lane < 8; ++lane) {
    const Ray& ray = packet.rays[lane < packet.count ? lane : 0];
    valid[lane] = lane < packet.count ? -1 : 0;
    query.ray.org_x[lane] = ray.origin.x;
    query.ray.org_y[lane] = ray.origin.y;
    query.ray.org_z[lane] = ray.origin.z;
    query.ray.tnear[lane] = ray.t_min;
    query.ray.dir_x[lane] = ray.direction.x;
    query.ray.dir_y[lane] = ray.direction.y;
    query.ray.dir_z[lane] = ray.direction.z;
    query.ray.time[lane] = 0.0f;
    query.ray.tfar[lane] = kInfinity;
    query.ray.mask[lane] = ~0u;
    query.ray.id[lane] = uint32_t(lane);
    query.ray.flags[lane] = 0;
    query.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect8(valid, handles_->scene, &context, &query);
  for (int lane = 0; lane < packet.count; ++lane)
    hits[lane] = query.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID
                     ? Hit{}
                     : Hit{query.ray.tfar[lane], triangle_ids_[query.hit.primID[lane]],
                           query.hit.u[lane], query.hit.v[lane]};
}

uint32_t EmbreeScene::occluded_packet(const RayPacket& packet, TraversalCounters& counters) const {
  for (int i = 0; i < packet.count; ++i)
    if (!embree_accepts(packet.rays[i], packet.rays[i].t_max))
      return Accel::occluded_packet(packet, counters);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // one block's shadow rays to one light
  alignas(32) int valid[8];
  RTCRay8 query;
  for (int lane = 0; lane < 8; ++lane) {
    const Ray& ray = packet.rays[lane < packet.count ? lane : 0];
    valid[lane] = lane < packet.count ? -1 : 0;
    query.org_x[lane] = ray.origin.x;
    query.org_y[lane] = ray.origin.y;
    query.org_z[lane] = ray.origin.z;
    query.tnear[lane] = ray.t_min;
    query.dir_x[lane] = ray.direction.x;
    query.dir_y[lane] = ray.direction.y;
    query.dir_z[lane] = ray.direction.z;
    query.time[lane] = 0.0f;
    query.tfar[lane] = ray.t_max;
    query.mask[lane] = ~0u;
    query.id[lane] = uint32_t(lane);
    query.flags[lane] = 0;
  }
  rtcOccluded8(valid, handles_->scene, &context, &query);
  uint32_t occluded = 0;
  for (int lane = 0; lane < packet.count; ++lane)
    if (query.tfar[lane] == -kInfinity) occluded |= 1u << lane;  // Embree's mark for a hit
  return occluded;
}

AccelStats EmbreeScene::stats() const {
  AccelStats s;
  s.triangle_references = triangle_ids_.size();
  s.bytes =
      size_t(std::max(0LL, allocated_bytes_.load())) + triangle_ids_.size() * sizeof(uint32_t);
  return s;
}

}  // namespace tracer
