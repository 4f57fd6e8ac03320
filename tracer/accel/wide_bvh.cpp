#include "tracer/accel/wide_bvh.h"

#include <algorithm>
#include <unordered_map>

#include "tracer/geometry/avx2.h"
#include "tracer/geometry/box_lanes.h"
#include "tracer/geometry/ray_packet_lanes.h"

namespace tracer {

template <int Width>
WideBvh<Width>::WideBvh(const Scene& scene, const BinnedSahBuilder::Config& config,
                        Intersector intersector)
    : depth_limit_(BinnedSahBuilder(config).depth_limit()) {
  BinaryBvh binary = BinnedSahBuilder(config).build(scene);
  tree_ = collapse_binary_bvh<Width>(binary);
  leaf_test_ = LeafTest<LeafTriangles>(
      scene, LeafTriangles(scene, std::move(binary.triangle_order), config.build), intersector);
}

namespace {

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
template <class Visit>
[[gnu::always_inline]] inline Hit WideBvh<Width>::closest_hit_with(const Ray& ray,
                                                                   TraversalCounters& counters,
                                                                   Visit&& visit) const {
  if (!is_traceable(ray)) return {};

  Hit best;
  if (tree_.nodes.empty()) return best;
  const RayBoxLanes<Width> query(ray);
  const LeafRay leaf_ray = leaf_test_.prepare(ray);
  StackEntry stack[kStackSize<Width>];
  int top = 0;
  stack[top++] = {0, 0, ray.t_min};
  while (top > 0) {
    const StackEntry entry = stack[--top];
    // Early exit: a box that starts beyond the best hit holds nothing nearer.
    // One entered exactly at best.t may still hold a lower id at that t.
    if (entry.t_entry > best.t) continue;
    visit(entry.child, entry.count);
    if (entry.count > 0) {
      counters.triangles_tested += entry.count;
      leaf_test_.closest(leaf_ray, entry.child, entry.count, best);
      continue;
    }
    const WideNode<Width>& node = tree_.nodes[entry.child];
    alignas(32) float t[Width];
    uint32_t mask = intersect_box_lanes(node.boxes, query, ray.t_min, best.t, t);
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
template <class Visit>
[[gnu::always_inline]] inline bool WideBvh<Width>::occluded_with(const Ray& ray,
                                                                 TraversalCounters& counters,
                                                                 Visit&& visit) const {
  if (!is_traceable(ray)) return false;

  if (tree_.nodes.empty()) return false;
  const RayBoxLanes<Width> query(ray);
  const LeafRay leaf_ray = leaf_test_.prepare(ray);
  StackEntry stack[kStackSize<Width>];
  int top = 0;
  stack[top++] = {0, 0, ray.t_min};
  while (top > 0) {
    const StackEntry entry = stack[--top];
    visit(entry.child, entry.count);
    if (entry.count > 0) {
      counters.triangles_tested += entry.count;
      if (leaf_test_.any(leaf_ray, entry.child, entry.count)) return true;
      continue;
    }
    // Any hit will do: the hit children in lane order, no sort.
    const WideNode<Width>& node = tree_.nodes[entry.child];
    alignas(32) float t[Width];
    uint32_t mask = intersect_box_lanes(node.boxes, query, ray.t_min, ray.t_max, t);
    counters.boxes_tested += Width;
    for (; mask != 0; mask &= mask - 1) {
      const int lane = __builtin_ctz(mask);
      stack[top++] = {node.child[lane], node.count[lane], t[lane]};
    }
  }
  return false;
}

template <int Width>
Hit WideBvh<Width>::closest_hit(const Ray& ray, TraversalCounters& counters) const {
  return closest_hit_with(ray, counters, [](uint32_t, uint32_t) {});
}

template <int Width>
bool WideBvh<Width>::occluded(const Ray& ray, TraversalCounters& counters) const {
  return occluded_with(ray, counters, [](uint32_t, uint32_t) {});
}

template <int Width>
Hit WideBvh<Width>::closest_hit_visiting(const Ray& ray, TraversalCounters& counters,
                                         VisitedBoxes& visited) const {
  std::vector<std::pair<uint32_t, uint32_t>> entries;
  const Hit hit = closest_hit_with(
      ray, counters, [&](uint32_t child, uint32_t count) { entries.emplace_back(child, count); });
  const VisitedBoxes boxes = box_indices(entries);
  visited.insert(visited.end(), boxes.begin(), boxes.end());
  return hit;
}

template <int Width>
bool WideBvh<Width>::occluded_visiting(const Ray& ray, TraversalCounters& counters,
                                       VisitedBoxes& visited) const {
  std::vector<std::pair<uint32_t, uint32_t>> entries;
  const bool occluded = occluded_with(
      ray, counters, [&](uint32_t child, uint32_t count) { entries.emplace_back(child, count); });
  const VisitedBoxes boxes = box_indices(entries);
  visited.insert(visited.end(), boxes.begin(), boxes.end());
  return occluded;
}

namespace {

// tree_boxes() in the order it lists them, and where each stack entry
// (a node's index with count 0, or a leaf's first triangle) landed there.
template <int Width>
struct WideBoxWalk {
  TreeBoxes boxes;
  std::unordered_map<uint64_t, uint32_t> index_of;  // (child << 32 | count) -> box

  static uint64_t key(uint32_t child, uint32_t count) { return uint64_t(child) << 32 | count; }

  explicit WideBoxWalk(const WideTree<Width>& tree) {
    if (tree.nodes.empty()) return;
    TreeBox root;
    for (int lane = 0; lane < Width; ++lane) root.box.extend(lane_box(tree.nodes[0], lane));
    boxes.boxes.push_back(root);
    index_of[key(0, 0)] = 0;
    // Parents before children: breadth first over (node, its box).
    std::vector<std::pair<uint32_t, uint32_t>> pending{{0, 0}};
    for (size_t next = 0; next < pending.size(); ++next) {
      const auto [node_index, box_index] = pending[next];
      const WideNode<Width>& node = tree.nodes[node_index];
      for (int lane = 0; lane < Width; ++lane) {
        const Aabb box = lane_box(node, lane);
        if (box.empty()) continue;  // an unused lane
        TreeBox child;
        child.box = box;
        child.parent = box_index;
        child.depth = boxes.boxes[box_index].depth + 1;
        child.first_triangle = node.count[lane] > 0 ? node.child[lane] : 0;
        child.triangle_count = node.count[lane];
        const auto index = uint32_t(boxes.boxes.size());
        boxes.boxes.push_back(child);
        index_of[key(node.child[lane], node.count[lane])] = index;
        if (node.count[lane] == 0) pending.emplace_back(node.child[lane], index);
      }
    }
  }

  static Aabb lane_box(const WideNode<Width>& node, int lane) {
    Aabb box;
    for (int axis = 0; axis < 3; ++axis) {
      box.lo[axis] = node.boxes.lo[axis][lane];
      box.hi[axis] = node.boxes.hi[axis][lane];
    }
    return box;
  }
};

}  // namespace

template <int Width>
TreeBoxes WideBvh<Width>::tree_boxes() const {
  TreeBoxes out = WideBoxWalk<Width>(tree_).boxes;
  if (!out.boxes.empty()) out.leaf_triangles = leaf_test_.triangles().order();
  return out;
}

template <int Width>
VisitedBoxes WideBvh<Width>::box_indices(
    const std::vector<std::pair<uint32_t, uint32_t>>& entries) const {
  const WideBoxWalk<Width> walk(tree_);
  VisitedBoxes out;
  for (const auto& [child, count] : entries)
    out.push_back(walk.index_of.at(walk.key(child, count)));
  return out;
}

namespace {

// A child waiting on the packet's stack: which rays entered it, and where.
struct PacketEntry {
  alignas(32) float t_entry[8];  // per ray; valid in `rays`
  uint32_t child;
  uint32_t count;
  uint32_t rays;  // bit per ray
};

// The packet's rays in lanes and their slab-test constants.
struct PacketBoxQuery {
  const __m256* inv;        // 1 / direction per axis
  __m256 origin_scaled[3];  // origin * inv per axis

  explicit PacketBoxQuery(const PacketLanes8& lanes) : inv(lanes.inv_direction) {
    for (int axis = 0; axis < 3; ++axis)
      origin_scaled[axis] = _mm256_mul_ps(lanes.rays.origin[axis], inv[axis]);
  }
};

// One child box of a node against every ray of the packet: the slab test of
// intersect_box, its near plane picked per ray by the sign of that ray's
// inverse direction. Bit i is set when ray i enters within [t_min, t_max];
// lo is then its entry.
[[gnu::always_inline]] inline uint32_t enter_child(const WideNode<8>& node, int lane,
                                                   const PacketBoxQuery& query, __m256 t_min,
                                                   __m256 t_max, __m256& lo) {
  lo = t_min;
  __m256 hi = t_max;
  for (int axis = 0; axis < 3; ++axis) {
    const __m256 box_lo = _mm256_broadcast_ss(&node.boxes.lo[axis][lane]);
    const __m256 box_hi = _mm256_broadcast_ss(&node.boxes.hi[axis][lane]);
    // blendv picks by the sign bit: hi is the near plane where inv < 0 (-0.0 too).
    const __m256 near_plane = _mm256_blendv_ps(box_lo, box_hi, query.inv[axis]);
    const __m256 far_plane = _mm256_blendv_ps(box_hi, box_lo, query.inv[axis]);
    // plane * inv - origin * inv in one fused step (as Embree does):
    // other rounding than intersect_box(), but boxes only cull, and
    // the padding of every box (binned_sah_builder.cpp) is far wider
    // than either rounding. Where inv is infinite both forms give NaN
    // or the right infinity, and NaN never narrows the interval.
    const __m256 t_near = _mm256_fmsub_ps(near_plane, query.inv[axis], query.origin_scaled[axis]);
    const __m256 t_far = _mm256_fmsub_ps(far_plane, query.inv[axis], query.origin_scaled[axis]);
    lo = _mm256_max_ps(t_near, lo);
    hi = _mm256_min_ps(t_far, hi);
  }
  return uint32_t(_mm256_movemask_ps(_mm256_cmp_ps(lo, hi, _CMP_LE_OQ)));
}

// The node's lanes that hold a child (unused lanes hold lo = +inf).
[[gnu::always_inline]] inline uint32_t used_lanes(const WideNode<8>& node) {
  return uint32_t(_mm256_movemask_ps(
      _mm256_cmp_ps(_mm256_load_ps(node.boxes.lo[0]), _mm256_set1_ps(kInfinity), _CMP_NEQ_OQ)));
}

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
    // The watertight test has no packet kernel; a ray that is not finite goes
    // one by one, where it is refused.
    if (!leaf_test_.tests_packets() || !traceable) {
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
    const PacketBoxQuery query(lanes);
    // Each ray's best hit so far, one lane per ray (Hit's fields in columns),
    // updated by blends: written out to hits[] at the end (and around a leaf
    // that its few rays test one by one).
    PacketHits best(hits, n);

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
        leaf_test_.closest(packet, rays, active, entry.child, entry.count, best);
        continue;
      }
      const WideNode<Width>& node = tree_.nodes[entry.child];
      counters.boxes_tested += uint64_t(Width) * uint64_t(__builtin_popcount(active));
      alignas(32) float t[Width][8];
      uint32_t child_rays[Width];
      float order_key[Width];
      int sorted[Width];
      int hit_children = 0;
      for (uint32_t lanes_left = used_lanes(node); lanes_left != 0; lanes_left &= lanes_left - 1) {
        const int lane = __builtin_ctz(lanes_left);
        __m256 lo;
        const uint32_t entered = active & enter_child(node, lane, query, rays.t_min, best.t, lo);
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
    best.store();
  }
}

// Any-hit packet traversal of 8 shadow rays, one per lane: the box test of
// closest_hit_packet against each ray's own [t_min, t_max], the children in
// lane order (any hit will do), and a ray leaves the packet once occluded.
// Each ray's answer is its occluded(): the leaf test is the scalar one's
// arithmetic lane for lane, and boxes only cull.
template <int Width>
uint32_t WideBvh<Width>::occluded_packet(const RayPacket& packet,
                                         TraversalCounters& counters) const {
  if constexpr (Width != 8) {
    return Accel::occluded_packet(packet, counters);
  } else {
    bool traceable = true;
    for (int i = 0; i < packet.count; ++i) traceable = traceable && is_traceable(packet.rays[i]);
    if (!leaf_test_.tests_packets() || !traceable) return Accel::occluded_packet(packet, counters);
    if (tree_.nodes.empty() || packet.count <= 0) return 0;
    const PacketLanes8 lanes = load_packet_lanes(packet);
    const RayLanes8& rays = lanes.rays;
    const PacketBoxQuery query(lanes);

    struct Entry {
      uint32_t child;
      uint32_t count;
      uint32_t rays;  // bit per ray that entered it
    };
    Entry stack[kStackSize<Width>];
    int top = 0;
    stack[top++] = {0, 0, lanes.valid};
    uint32_t occluded = 0;
    while (top > 0) {
      const Entry entry = stack[--top];
      const uint32_t active = entry.rays & ~occluded;
      if (active == 0) continue;
      if (entry.count > 0) {
        counters.triangles_tested += uint64_t(entry.count) * uint64_t(__builtin_popcount(active));
        occluded |=
            leaf_test_.occluded(packet, rays, lanes.t_max, active, entry.child, entry.count);
        if (occluded == lanes.valid) break;
        continue;
      }
      const WideNode<Width>& node = tree_.nodes[entry.child];
      counters.boxes_tested += uint64_t(Width) * uint64_t(__builtin_popcount(active));
      for (uint32_t lanes_left = used_lanes(node); lanes_left != 0; lanes_left &= lanes_left - 1) {
        const int lane = __builtin_ctz(lanes_left);
        __m256 lo;
        const uint32_t entered =
            active & enter_child(node, lane, query, rays.t_min, lanes.t_max, lo);
        if (entered != 0) stack[top++] = {node.child[lane], node.count[lane], entered};
      }
    }
    return occluded;
  }
}

template <int Width>
bool WideBvh<Width>::traces_shadow_packets() const {
  return traces_packets();
}

template <int Width>
bool WideBvh<Width>::traces_packets() const {
  return Width == 8 && leaf_test_.tests_packets();
}

template <int Width>
AccelStats WideBvh<Width>::stats() const {
  AccelStats s;
  s.nodes = tree_.nodes.size();
  s.leaves = tree_.leaves;
  s.max_leaf_triangles = tree_.max_leaf_triangles;
  s.triangle_references = leaf_test_.triangles().size();
  s.depth = tree_.depth;
  s.depth_limit = depth_limit_;
  s.bytes = tree_.nodes.size() * sizeof(WideNode<Width>) + leaf_test_.bytes();
  return s;
}

template class WideBvh<4>;
template class WideBvh<8>;

}  // namespace tracer
