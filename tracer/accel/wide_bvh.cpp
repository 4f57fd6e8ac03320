#include "tracer/accel/wide_bvh.h"

#include <algorithm>

#include "tracer/geometry/ray_packet_lanes.h"

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace tracer {

template <int Width>
WideBvh<Width>::WideBvh(const Scene& scene, const BinnedSahBuilder::Config& config,
                        Intersector intersector)
    : depth_limit_(BinnedSahBuilder(config).depth_limit()) {
  if (intersector == Intersector::watertight)
    watertight_ = std::make_unique<WatertightTriangles>(scene);
  BinaryBvh binary = BinnedSahBuilder(config).build(scene);
  tree_ = collapse_binary_bvh<Width>(binary);
  triangles_ = LeafTriangles(scene, std::move(binary.triangle_order), config.build);
}

namespace {

#if defined(__AVX__)
// The register holding one float per child lane.
template <int Width>
struct ChildLanes;
template <>
struct ChildLanes<8> {
  using type = __m256;
};
template <>
struct ChildLanes<4> {
  using type = __m128;
};
#endif

// Per-ray constants of the child-box test, broadcast once per ray.
template <int Width>
struct WideBoxQuery {
  RayBoxQuery scalar;
#if defined(__AVX__)
  using Lanes = typename ChildLanes<Width>::type;
  Lanes origin[3];
  Lanes inv_direction[3];
#endif
  explicit WideBoxQuery(const Ray& ray) : scalar(ray) {
#if defined(__AVX__)
    for (int axis = 0; axis < 3; ++axis) {
      if constexpr (Width == 8) {
        origin[axis] = _mm256_set1_ps(scalar.origin[axis]);
        inv_direction[axis] = _mm256_set1_ps(scalar.inv_direction[axis]);
      } else {
        origin[axis] = _mm_set1_ps(scalar.origin[axis]);
        inv_direction[axis] = _mm_set1_ps(scalar.inv_direction[axis]);
      }
    }
#endif
  }
};

// intersect_box() on every lane of the node, with the same operations and the
// same NaN rule as child_boxes.h (a NaN distance never narrows the interval:
// max/min return their second operand when either is NaN). Bit i set when
// child i is entered within [t_min, t_max]; t_entry[i] is its entry then.
template <int Width>
inline uint32_t intersect_children(const WideNode<Width>& node, const WideBoxQuery<Width>& q,
                                   float t_min, float t_max, float (&t_entry)[Width]) {
#if defined(__AVX__)
  if constexpr (Width == 8) {
    __m256 lo = _mm256_set1_ps(t_min);
    __m256 hi = _mm256_set1_ps(t_max);
    for (int axis = 0; axis < 3; ++axis) {
      const bool negative = q.scalar.negative[axis];
      const __m256 near_plane = _mm256_load_ps(negative ? node.hi[axis] : node.lo[axis]);
      const __m256 far_plane = _mm256_load_ps(negative ? node.lo[axis] : node.hi[axis]);
      const __m256 t_near =
          _mm256_mul_ps(_mm256_sub_ps(near_plane, q.origin[axis]), q.inv_direction[axis]);
      const __m256 t_far =
          _mm256_mul_ps(_mm256_sub_ps(far_plane, q.origin[axis]), q.inv_direction[axis]);
      lo = _mm256_max_ps(t_near, lo);
      hi = _mm256_min_ps(t_far, hi);
    }
    _mm256_storeu_ps(t_entry, lo);
    return uint32_t(_mm256_movemask_ps(_mm256_cmp_ps(lo, hi, _CMP_LE_OQ)));
  } else {
    __m128 lo = _mm_set1_ps(t_min);
    __m128 hi = _mm_set1_ps(t_max);
    for (int axis = 0; axis < 3; ++axis) {
      const bool negative = q.scalar.negative[axis];
      const __m128 near_plane = _mm_load_ps(negative ? node.hi[axis] : node.lo[axis]);
      const __m128 far_plane = _mm_load_ps(negative ? node.lo[axis] : node.hi[axis]);
      const __m128 t_near =
          _mm_mul_ps(_mm_sub_ps(near_plane, q.origin[axis]), q.inv_direction[axis]);
      const __m128 t_far = _mm_mul_ps(_mm_sub_ps(far_plane, q.origin[axis]), q.inv_direction[axis]);
      lo = _mm_max_ps(t_near, lo);
      hi = _mm_min_ps(t_far, hi);
    }
    _mm_storeu_ps(t_entry, lo);
    return uint32_t(_mm_movemask_ps(_mm_cmp_ps(lo, hi, _CMP_LE_OQ)));
  }
#else
  uint32_t mask = 0;
  for (int i = 0; i < Width; ++i) {
    float lo = t_min, hi = t_max;
    for (int axis = 0; axis < 3; ++axis) {
      const bool negative = q.scalar.negative[axis];
      const float t_near = ((negative ? node.hi : node.lo)[axis][i] - q.scalar.origin[axis]) *
                           q.scalar.inv_direction[axis];
      const float t_far = ((negative ? node.lo : node.hi)[axis][i] - q.scalar.origin[axis]) *
                          q.scalar.inv_direction[axis];
      lo = t_near > lo ? t_near : lo;
      hi = t_far < hi ? t_far : hi;
    }
    t_entry[i] = lo;
    mask |= uint32_t(lo <= hi) << i;
  }
  return mask;
#endif
}

// A child waiting on the stack: a node (count 0) or a leaf's triangle range.
struct StackEntry {
  uint32_t child;
  uint32_t count;
  float t_entry;
};

// Every wide level may leave Width - 1 siblings behind.
template <int Width>
constexpr int kStackSize = kMaxBinaryBvhDepth*(Width - 1) + Width + 1;

}  // namespace

template <int Width>
Hit WideBvh<Width>::closest_hit(const Ray& ray, TraversalCounters& counters) const {
  if (!is_traceable(ray)) return {};

  Hit best;
  if (tree_.nodes.empty()) return best;
  const WideBoxQuery<Width> query(ray);
  const ShearedRay sheared = watertight_ ? ShearedRay(ray) : ShearedRay();
  StackEntry stack[kStackSize<Width>];
  int top = 0;
  stack[top++] = {0, 0, ray.t_min};
  while (top > 0) {
    const StackEntry entry = stack[--top];
    // Early exit: a box that starts beyond the best hit holds nothing nearer.
    // One entered exactly at best.t may still hold a lower id at that t.
    if (entry.t_entry > best.t) continue;
    if (entry.count > 0) {
      counters.triangles_tested += entry.count;
      if (watertight_)
        watertight_->closest_of(sheared, &triangles_.order()[entry.child], entry.count, best);
      else
        triangles_.closest_in_range(ray, entry.child, entry.count, best);
      continue;
    }
    const WideNode<Width>& node = tree_.nodes[entry.child];
    alignas(32) float t[Width];
    uint32_t mask = intersect_children(node, query, ray.t_min, best.t, t);
    counters.boxes_tested += Width;
    if (mask == 0) continue;
    if ((mask & (mask - 1)) == 0) {  // one child: no sort
      const int lane = __builtin_ctz(mask);
      stack[top++] = {node.child[lane], node.count[lane], t[lane]};
      continue;
    }
    // Insertion sort, farthest first, so the nearest is popped next.
    int sorted[Width];
    int n = 0;
    for (; mask != 0; mask &= mask - 1) {
      const int lane = __builtin_ctz(mask);
      int j = n++;
      for (; j > 0 && t[sorted[j - 1]] < t[lane]; --j) sorted[j] = sorted[j - 1];
      sorted[j] = lane;
    }
    for (int i = 0; i < n; ++i) {
      const int lane = sorted[i];
      stack[top++] = {node.child[lane], node.count[lane], t[lane]};
    }
  }
  return best;
}

template <int Width>
bool WideBvh<Width>::occluded(const Ray& ray, TraversalCounters& counters) const {
  if (!is_traceable(ray)) return false;

  if (tree_.nodes.empty()) return false;
  const WideBoxQuery<Width> query(ray);
  const ShearedRay sheared = watertight_ ? ShearedRay(ray) : ShearedRay();
  StackEntry stack[kStackSize<Width>];
  int top = 0;
  stack[top++] = {0, 0, ray.t_min};
  while (top > 0) {
    const StackEntry entry = stack[--top];
    if (entry.count > 0) {
      counters.triangles_tested += entry.count;
      if (watertight_ ? watertight_->any_of(sheared, &triangles_.order()[entry.child], entry.count,
                                            ray.t_max)
                      : triangles_.any_in_range(ray, entry.child, entry.count))
        return true;
      continue;
    }
    // Any hit will do: the hit children in lane order, no sort.
    const WideNode<Width>& node = tree_.nodes[entry.child];
    alignas(32) float t[Width];
    uint32_t mask = intersect_children(node, query, ray.t_min, ray.t_max, t);
    counters.boxes_tested += Width;
    for (; mask != 0; mask &= mask - 1) {
      const int lane = __builtin_ctz(mask);
      stack[top++] = {node.child[lane], node.count[lane], t[lane]};
    }
  }
  return false;
}

#if defined(__AVX2__)
namespace {

// A child waiting on the packet's stack: which rays entered it, and where.
struct PacketEntry {
  alignas(32) float t_entry[8];  // per ray; valid in `rays`
  uint32_t child;
  uint32_t count;
  uint32_t rays;  // bit per ray
};

// The 8 rays' best hits, one lane per ray.
struct PacketHits {
  __m256 t = _mm256_set1_ps(kInfinity);
  __m256i triangle = _mm256_set1_epi32(-1);  // kNoTriangle
  __m256 u = _mm256_setzero_ps();
  __m256 v = _mm256_setzero_ps();

  // is_closer(), lane by lane, for one triangle's hits in the lanes of `hit`.
  void keep_closer(const LaneHits8& h, uint32_t id, __m256 hit) {
    const __m256i ids = _mm256_set1_epi32(int(id));
    // Unsigned id < triangle, as signed after flipping the sign bits.
    const __m256i flip = _mm256_set1_epi32(int(0x80000000u));
    const __m256 lower_id = _mm256_castsi256_ps(
        _mm256_cmpgt_epi32(_mm256_xor_si256(triangle, flip), _mm256_xor_si256(ids, flip)));
    const __m256 closer = _mm256_or_ps(_mm256_cmp_ps(h.t, t, _CMP_LT_OQ),
                                       _mm256_and_ps(_mm256_cmp_ps(h.t, t, _CMP_EQ_OQ), lower_id));
    const __m256 take = _mm256_and_ps(hit, closer);
    t = _mm256_blendv_ps(t, h.t, take);
    u = _mm256_blendv_ps(u, h.u, take);
    v = _mm256_blendv_ps(v, h.v, take);
    triangle = _mm256_castps_si256(
        _mm256_blendv_ps(_mm256_castsi256_ps(triangle), _mm256_castsi256_ps(ids), take));
  }
  void store(Hit* hits, int n) const {
    alignas(32) float ts[8], us[8], vs[8];
    alignas(32) uint32_t ids[8];
    _mm256_store_ps(ts, t);
    _mm256_store_ps(us, u);
    _mm256_store_ps(vs, v);
    _mm256_store_si256(reinterpret_cast<__m256i*>(ids), triangle);
    for (int i = 0; i < n; ++i) hits[i] = {ts[i], ids[i], us[i], vs[i]};
  }
  void load(const Hit* hits, int n) {
    alignas(32) float ts[8], us[8], vs[8];
    alignas(32) uint32_t ids[8];
    _mm256_store_ps(ts, t);  // the spare lanes keep their values
    _mm256_store_ps(us, u);
    _mm256_store_ps(vs, v);
    _mm256_store_si256(reinterpret_cast<__m256i*>(ids), triangle);
    for (int i = 0; i < n; ++i) {
      ts[i] = hits[i].t;
      ids[i] = hits[i].triangle;
      us[i] = hits[i].u;
      vs[i] = hits[i].v;
    }
    t = _mm256_load_ps(ts);
    u = _mm256_load_ps(us);
    v = _mm256_load_ps(vs);
    triangle = _mm256_load_si256(reinterpret_cast<const __m256i*>(ids));
  }
};

}  // namespace

// Packet traversal of 8 rays, one per lane: each node's child boxes are tested
// one child at a time against all rays (the slab test of intersect_box, its
// near plane picked per ray by the sign of that ray's inverse direction), and
// each leaf triangle once against all rays that reached the leaf, with the
// arithmetic of intersect_triangle() lane for lane. A ray is culled exactly
// where its single-ray traversal would cull it (entry beyond its own best
// hit), so its hit is the single ray's.
template <int Width>
void WideBvh<Width>::closest_hit_packet(const RayPacket& packet, Hit* hits,
                                        TraversalCounters& counters) const {
  if constexpr (Width != 8) {
    Accel::closest_hit_packet(packet, hits, counters);
  } else {
    bool traceable = true;
    for (int i = 0; i < packet.count; ++i) traceable = traceable && is_traceable(packet.rays[i]);
    // The packet kernel is Moller-Trumbore's lanes; a ray that is not finite
    // goes one by one, where it is refused.
    if (watertight_ || !traceable) {
      Accel::closest_hit_packet(packet, hits, counters);
      return;
    }
    const int n = packet.count;
    if (tree_.nodes.empty() || n <= 0) {
      for (int i = 0; i < n; ++i) hits[i] = Hit{};
      return;
    }
    const PacketLanes8 lanes = load_packet_lanes(packet);
    const RayLanes8& rays = lanes.rays;
    const __m256* inv = lanes.inv_direction;
    __m256 origin_scaled[3];
    for (int axis = 0; axis < 3; ++axis)
      origin_scaled[axis] = _mm256_mul_ps(rays.origin[axis], inv[axis]);
    // Each ray's best hit so far, one lane per ray (Hit's fields in columns),
    // updated by blends: written out to hits[] once, at the end.
    PacketHits best;

    PacketEntry stack[kStackSize<Width>];
    int top = 0;
    stack[top] = {{}, 0, 0, lanes.valid};
    _mm256_store_ps(stack[top].t_entry, rays.t_min);
    ++top;
    while (top > 0) {
      const PacketEntry& entry = stack[--top];
      // The rays whose own best hit is not nearer than their entry.
      const uint32_t active = entry.rays & uint32_t(_mm256_movemask_ps(_mm256_cmp_ps(
                                               _mm256_load_ps(entry.t_entry), best.t, _CMP_LE_OQ)));
      if (active == 0) continue;
      if (entry.count > 0) {
        counters.triangles_tested += uint64_t(entry.count) * uint64_t(__builtin_popcount(active));
        // Fewer rays than triangles: each ray against the leaf 8 triangles
        // at a time, as closest_hit() does (the same arithmetic either way).
        if (uint32_t(__builtin_popcount(active)) < entry.count) {
          best.store(hits, n);
          for (uint32_t mask = active; mask != 0; mask &= mask - 1) {
            const int lane = __builtin_ctz(mask);
            triangles_.closest_in_range(packet.rays[lane], entry.child, entry.count, hits[lane]);
          }
          best.load(hits, n);
          continue;
        }
        const __m256 active_lanes = lane_mask(active);
        for (uint32_t i = entry.child; i < entry.child + entry.count; ++i) {
          TriangleLanes8 triangle;
          for (int axis = 0; axis < 3; ++axis) {
            triangle.v0[axis] = _mm256_broadcast_ss(triangles_.row(0 + axis) + i);
            triangle.e1[axis] = _mm256_broadcast_ss(triangles_.row(3 + axis) + i);
            triangle.e2[axis] = _mm256_broadcast_ss(triangles_.row(6 + axis) + i);
          }
          const LaneHits8 h = intersect_lanes</*kEarlyOut=*/true>(rays, triangle);
          const __m256 hit = _mm256_and_ps(h.hit, active_lanes);
          if (!_mm256_testz_ps(hit, hit)) best.keep_closer(h, triangles_.id(i), hit);
        }
        continue;
      }
      const WideNode<Width>& node = tree_.nodes[entry.child];
      counters.boxes_tested += uint64_t(Width) * uint64_t(__builtin_popcount(active));
      alignas(32) float t[Width][8];
      uint32_t child_rays[Width];
      float order_key[Width];
      int sorted[Width];
      int hit_children = 0;
      // Unused lanes hold lo = +inf.
      const uint32_t used = uint32_t(_mm256_movemask_ps(
          _mm256_cmp_ps(_mm256_load_ps(node.lo[0]), _mm256_set1_ps(kInfinity), _CMP_NEQ_OQ)));
      for (uint32_t lanes_left = used; lanes_left != 0; lanes_left &= lanes_left - 1) {
        const int lane = __builtin_ctz(lanes_left);
        __m256 lo = rays.t_min;
        __m256 hi = best.t;
        for (int axis = 0; axis < 3; ++axis) {
          const __m256 box_lo = _mm256_broadcast_ss(&node.lo[axis][lane]);
          const __m256 box_hi = _mm256_broadcast_ss(&node.hi[axis][lane]);
          // blendv picks by the sign bit: hi is the near plane where inv < 0 (-0.0 too).
          const __m256 near_plane = _mm256_blendv_ps(box_lo, box_hi, inv[axis]);
          const __m256 far_plane = _mm256_blendv_ps(box_hi, box_lo, inv[axis]);
          // plane * inv - origin * inv in one fused step (as Embree does):
          // other rounding than intersect_box(), but boxes only cull, and
          // the padding of every box (binned_sah_builder.cpp) is far wider
          // than either rounding. Where inv is infinite both forms give NaN
          // or the right infinity, and NaN never narrows the interval.
          const __m256 t_near = _mm256_fmsub_ps(near_plane, inv[axis], origin_scaled[axis]);
          const __m256 t_far = _mm256_fmsub_ps(far_plane, inv[axis], origin_scaled[axis]);
          lo = _mm256_max_ps(t_near, lo);
          hi = _mm256_min_ps(t_far, hi);
        }
        const uint32_t entered =
            active & uint32_t(_mm256_movemask_ps(_mm256_cmp_ps(lo, hi, _CMP_LE_OQ)));
        if (entered == 0) continue;
        _mm256_store_ps(t[lane], lo);
        child_rays[lane] = entered;
        order_key[lane] = t[lane][__builtin_ctz(entered)];  // the first ray's entry orders them
        int j = hit_children++;
        for (; j > 0 && order_key[sorted[j - 1]] < order_key[lane]; --j) sorted[j] = sorted[j - 1];
        sorted[j] = lane;
      }
      for (int k = 0; k < hit_children; ++k) {  // farthest first: the nearest is popped next
        const int lane = sorted[k];
        PacketEntry& pushed = stack[top++];
        std::copy(t[lane], t[lane] + 8, pushed.t_entry);
        pushed.child = node.child[lane];
        pushed.count = node.count[lane];
        pushed.rays = child_rays[lane];
      }
    }
    best.store(hits, n);
  }
}

template <int Width>
bool WideBvh<Width>::traces_packets() const {
  return Width == 8 && !watertight_;
}
#else
template <int Width>
void WideBvh<Width>::closest_hit_packet(const RayPacket& packet, Hit* hits,
                                        TraversalCounters& counters) const {
  Accel::closest_hit_packet(packet, hits, counters);
}
template <int Width>
bool WideBvh<Width>::traces_packets() const {
  return false;
}
#endif

template <int Width>
AccelStats WideBvh<Width>::stats() const {
  AccelStats s;
  s.nodes = tree_.nodes.size();
  s.leaves = tree_.leaves;
  s.max_leaf_triangles = tree_.max_leaf_triangles;
  s.triangle_references = triangles_.size();
  s.depth = tree_.depth;
  s.depth_limit = depth_limit_;
  s.bytes = tree_.nodes.size() * sizeof(WideNode<Width>) + triangles_.bytes() +
            (watertight_ ? watertight_->bytes() : 0);
  return s;
}

template class WideBvh<4>;
template class WideBvh<8>;

}  // namespace tracer
