#pragma once
// The one leaf test of the exact structures: the ray-triangle test picked by
// --intersector (intersector.h) over a range of a structure's triangles, in
// the structure's leaf order. The structure hands over its own layout of the
// Moller-Trumbore form (Moller & Trumbore, JGT 1997: v0, e1 = v1 - v0,
// e2 = v2 - v0). The watertight test (Woop, Benthin & Wald, JCGT 2013) needs
// the corners as stored, so for it the leaf test keeps the scene's corners by
// triangle id (watertight_triangles.h), unless the layout holds them itself.
// The tree is the same for either test.
//
// The test is picked once per leaf range, never per triangle. Either way the
// hit kept is the least by is_closer() (ray.h): among equal distances the
// lower triangle id, whatever order the leaf holds its triangles in.
//
// The layouts, each for its structure's reason:
//   LeafTriangles       leaf_triangles.h: rows in leaf order, 8 triangles a
//                       test (octree, sah, wide; wide's packets too)
//   FlatTriangleArrays  flat_triangles.h: by id, one triangle at a time, as
//                       the report's stage 4 (flat)
//   CornerTriangles     nested_shapes.h: corners shape after shape, the edges
//                       formed per ray, as the report's stages 1-3 (nested)
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>

#include "tracer/accel/intersector.h"
#include "tracer/accel/watertight_triangles.h"
#include "tracer/geometry/ray.h"
#include "tracer/geometry/ray_packet.h"
#include "tracer/geometry/ray_packet_lanes.h"
#include "tracer/geometry/triangle_intersect.h"
#include "tracer/geometry/watertight_intersect.h"
#include "tracer/scene/scene.h"

namespace tracer {

// What a layout gives the leaf test, for leaf positions i (its own order):
// the triangle id at i, and the Moller-Trumbore test over [first, first + count).
template <typename T>
concept LeafLayout = requires(const T& layout, const Ray& ray, uint32_t i, Hit& best) {
  { layout.id(i) } -> std::convertible_to<uint32_t>;
  layout.closest_in_range(ray, i, i, best);  // keeps the closest hit in best, by is_closer
  { layout.first_occluder_in_range(ray, i, i) } -> std::convertible_to<uint32_t>;
  { layout.bytes() } -> std::convertible_to<size_t>;
};

// A layout that also tests 8 rays of a packet at once (one ray per lane).
template <typename T>
concept PacketLeafLayout = LeafLayout<T> &&
    requires(const T& layout, const RayPacket& packet, const RayLanes8& rays, PacketHits& best,
             __m256 t_max) {
  layout.closest_in_range(packet, rays, uint32_t(0), uint32_t(0), uint32_t(0), best);
  {
    layout.occluded_in_range(packet, rays, t_max, uint32_t(0), uint32_t(0), uint32_t(0))
    } -> std::convertible_to<uint32_t>;
};

// A layout that keeps the scene's corners itself and runs the watertight
// test on them, so the leaf test needs no second copy.
template <typename T>
concept CornerLeafLayout = LeafLayout<T> &&
    requires(const T& layout, const ShearedRay& ray, uint32_t i, TriangleHit& hit) {
  { layout.intersect_watertight(ray, i, hit) } -> std::convertible_to<bool>;
};

// A ray as the leaf test takes it: the ray and, for the watertight test, its
// shear, computed once per ray rather than once per triangle.
struct LeafRay {
  LeafRay(const Ray& r, bool watertight)
      : ray(r), sheared(watertight ? ShearedRay(r) : ShearedRay()) {}
  const Ray& ray;
  ShearedRay sheared;  // the default (hits nothing) unless the test is watertight
};

template <LeafLayout Triangles>
class LeafTest {
 public:
  LeafTest() = default;  // no triangles
  LeafTest(const Scene& scene, Triangles triangles, Intersector intersector)
      : triangles_(std::move(triangles)), watertight_(intersector == Intersector::watertight) {
    if constexpr (!CornerLeafLayout<Triangles>)
      if (watertight_) corners_ = std::make_unique<const WatertightTriangles>(scene);
  }

  Intersector intersector() const {
    return watertight_ ? Intersector::watertight : Intersector::moller_trumbore;
  }
  const Triangles& triangles() const { return triangles_; }
  size_t bytes() const { return triangles_.bytes() + (corners_ ? corners_->bytes() : 0); }

  // Once per ray, before its first leaf.
  LeafRay prepare(const Ray& ray) const { return LeafRay(ray, watertight_); }

  // The closest hit among the triangles at leaf positions [first, first +
  // count) for t > ray.t_min, kept in best if closer (by is_closer).
  void closest(const LeafRay& ray, uint32_t first, uint32_t count, Hit& best) const {
    if (!watertight_)
      triangles_.closest_in_range(ray.ray, first, count, best);
    else if constexpr (PacketLeafLayout<Triangles>)
      best = closest_watertight_out_of_line(ray.sheared, first, count, best);
    else
      best = closest_watertight(ray.sheared, first, count, best);
  }

  // The first of them, in leaf order, hit at ray.t_min < t < ray.t_max;
  // first + count when none is. For a structure that counts the triangles it
  // tests before a shadow ray stops (the brute-force ones).
  uint32_t first_occluder(const LeafRay& ray, uint32_t first, uint32_t count) const {
    if (!watertight_) return triangles_.first_occluder_in_range(ray.ray, first, count);
    return first_occluder_watertight(ray.sheared, ray.ray.t_max, first, count);
  }
  // True when one of them is.
  bool any(const LeafRay& ray, uint32_t first, uint32_t count) const {
    return first_occluder(ray, first, count) < first + count;
  }

  // True when closest() below may be called: the packet kernel is
  // Moller-Trumbore's lanes, and the watertight test has no 8-ray form.
  bool tests_packets() const requires PacketLeafLayout<Triangles> { return !watertight_; }
  // The rays of `active` (bit per lane of `rays`, loaded from `packet`)
  // against the same triangles, each ray's closest hit kept in its lane of
  // best: bit for bit each ray's closest() alone. Only when tests_packets().
  void closest(const RayPacket& packet, const RayLanes8& rays, uint32_t active, uint32_t first,
               uint32_t count, PacketHits& best) const requires PacketLeafLayout<Triangles> {
    triangles_.closest_in_range(packet, rays, active, first, count, best);
  }
  // The rays of `active` that one of them occludes (t_min < t < t_max, each
  // ray's t_max in its lane), as a bit mask: bit for bit each ray's any().
  // Only when tests_packets().
  uint32_t occluded(const RayPacket& packet, const RayLanes8& rays, __m256 t_max, uint32_t active,
                    uint32_t first, uint32_t count) const requires PacketLeafLayout<Triangles> {
    return triangles_.occluded_in_range(packet, rays, t_max, active, first, count);
  }

 private:
  bool intersect_watertight(const ShearedRay& ray, uint32_t i, TriangleHit& hit) const {
    if constexpr (CornerLeafLayout<Triangles>)
      return triangles_.intersect_watertight(ray, i, hit);
    else
      return corners_->intersect(ray, triangles_.id(i), hit);
  }
  Hit closest_watertight(const ShearedRay& ray, uint32_t first, uint32_t count, Hit best) const {
    for (uint32_t i = first; i < first + count; ++i) {
      TriangleHit h;
      const uint32_t id = triangles_.id(i);
      if (intersect_watertight(ray, i, h) && is_closer(h.t, id, best)) best = {h.t, id, h.u, h.v};
    }
    return best;
  }
  uint32_t first_occluder_watertight(const ShearedRay& ray, float t_max, uint32_t first,
                                     uint32_t count) const {
    const uint32_t end = first + count;
    for (uint32_t i = first; i < end; ++i) {
      TriangleHit h;
      if (intersect_watertight(ray, i, h) && h.t < t_max) return i;
    }
    return end;
  }

  // Out of line for the trees: their closest-hit loops inline the 8-lane
  // Moller-Trumbore kernel, and the watertight loop's code and registers
  // beside it cost that path up to 5% more instructions (the wide BVH, by
  // callgrind). The best hit goes by value, so the caller may keep it in
  // registers. The brute-force layouts keep their own loops out of line
  // instead, and the occlusion loops are short enough to stay inline.
  [[gnu::noinline]] Hit closest_watertight_out_of_line(const ShearedRay& ray, uint32_t first,
                                                       uint32_t count, Hit best) const {
    return closest_watertight(ray, first, count, best);
  }

  Triangles triangles_;  // the structure's layout, leaf order
  bool watertight_ = false;
  // The scene's corners by id, for the watertight test on a layout without them.
  std::unique_ptr<const WatertightTriangles> corners_;
};

}  // namespace tracer
