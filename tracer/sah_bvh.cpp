#include "tracer/sah_bvh.h"

#include <algorithm>
#include <future>
#include <system_error>

#include "tracer/flat_triangles.h"
#include "tracer/triangle_intersect.h"
#include "tracer/triangle_intersect8.h"

namespace tracer {

SahBvh::SahBvh(const Scene& scene, const BinnedSahBuilder::Config& config)
    : tree_(BinnedSahBuilder(config).build(scene)),
      depth_limit_(BinnedSahBuilder(config).depth_limit()) {
  const size_t n = tree_.triangle_order.size();
  stride_ = (n + 7 + 7) / 8 * 8;  // 7 lanes of padding, rounded to whole 32-byte rows
  rows_.assign(kRows * stride_, 0.0f);
  const auto fill = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const TriangleEdges t = triangle_edges(scene, tree_.triangle_order[i]);
      for (int axis = 0; axis < 3; ++axis) {
        rows_[size_t(0 + axis) * stride_ + i] = t.v0[axis];
        rows_[size_t(3 + axis) * stride_ + i] = t.e1[axis];
        rows_[size_t(6 + axis) * stride_ + i] = t.e2[axis];
      }
    }
  };
  // Half each on two threads for a big parallel build: every slot is written
  // once, from the same triangle, whoever writes it.
  if (config.build == BuildMode::parallel && n >= (1u << 16)) {
    try {
      std::future<void> first_half = std::async(std::launch::async, fill, size_t(0), n / 2);
      fill(n / 2, n);
      first_half.get();
      return;
    } catch (const std::system_error&) {
      // the system refused a thread: fill it all here
    }
  }
  fill(0, n);
}

#if defined(__AVX2__)
namespace {
// Lanes first .. first + 7 of the rows, whichever leaf they belong to: the
// caller masks off the lanes past its leaf.
TriangleLanes8 load_lanes(const float* rows, size_t stride, uint32_t first) {
  TriangleLanes8 lanes;
  for (int axis = 0; axis < 3; ++axis) {
    lanes.v0[axis] = _mm256_loadu_ps(rows + size_t(0 + axis) * stride + first);
    lanes.e1[axis] = _mm256_loadu_ps(rows + size_t(3 + axis) * stride + first);
    lanes.e2[axis] = _mm256_loadu_ps(rows + size_t(6 + axis) * stride + first);
  }
  return lanes;
}
inline uint32_t lane_mask(uint32_t lanes) { return lanes >= 8 ? 0xffu : (1u << lanes) - 1u; }
}  // namespace

inline void SahBvh::closest_in_leaf(const Ray& ray, const BvhNode& leaf, Hit& best) const {
  const uint32_t end = leaf.first + leaf.count;
  for (uint32_t first = leaf.first; first < end; first += 8) {
    TriangleHits8 hits;
    uint32_t mask =
        intersect_lanes(ray, load_lanes(rows_.data(), stride_, first), hits) & lane_mask(end - first);
    for (; mask != 0; mask &= mask - 1) {
      const int lane = __builtin_ctz(mask);
      const uint32_t id = tree_.triangle_order[first + uint32_t(lane)];
      if (is_closer(hits.t[lane], id, best)) best = {hits.t[lane], id, hits.u[lane], hits.v[lane]};
    }
  }
}

inline bool SahBvh::any_in_leaf(const Ray& ray, const BvhNode& leaf) const {
  const uint32_t end = leaf.first + leaf.count;
  for (uint32_t first = leaf.first; first < end; first += 8) {
    TriangleHits8 hits;
    uint32_t mask =
        intersect_lanes(ray, load_lanes(rows_.data(), stride_, first), hits) & lane_mask(end - first);
    for (; mask != 0; mask &= mask - 1)
      if (hits.t[__builtin_ctz(mask)] < ray.t_max) return true;
  }
  return false;
}
#else
namespace {
bool test_one(const float* rows, size_t stride, const Ray& ray, uint32_t i, TriangleHit& hit) {
  const auto vec = [&](int row0) {
    return glm::vec3(rows[size_t(row0) * stride + i], rows[size_t(row0 + 1) * stride + i],
                     rows[size_t(row0 + 2) * stride + i]);
  };
  return intersect_triangle(ray, vec(0), vec(3), vec(6), hit);
}
}  // namespace

inline void SahBvh::closest_in_leaf(const Ray& ray, const BvhNode& leaf, Hit& best) const {
  for (uint32_t i = leaf.first; i < leaf.first + leaf.count; ++i) {
    TriangleHit h;
    const uint32_t id = tree_.triangle_order[i];
    if (test_one(rows_.data(), stride_, ray, i, h) && is_closer(h.t, id, best))
      best = {h.t, id, h.u, h.v};
  }
}

inline bool SahBvh::any_in_leaf(const Ray& ray, const BvhNode& leaf) const {
  for (uint32_t i = leaf.first; i < leaf.first + leaf.count; ++i) {
    TriangleHit h;
    if (test_one(rows_.data(), stride_, ray, i, h) && h.t < ray.t_max) return true;
  }
  return false;
}
#endif

namespace {
// Bit i set when child i's box is entered at some t in [t_min, t_max]; t_entry[i]
// is that entry. Two scalar slab tests, whose sign branches the CPU predicts
// and runs ahead of: an AVX2 test of both boxes at once (each 32-byte node
// permuted into near and far planes) measured 1.7x slower on this machine,
// and a branch-free plane choice (planes indexed by the direction signs) and
// a branch-free push of the farther child about 5% slower.
inline uint32_t intersect_children(const BvhNodePair& pair, const RayBoxQuery& query, float t_min,
                                   float t_max, float (&t_entry)[2]) {
  const bool hit0 = intersect_box(pair.child[0].box, query, t_min, t_max, t_entry[0]);
  const bool hit1 = intersect_box(pair.child[1].box, query, t_min, t_max, t_entry[1]);
  return uint32_t(hit0) | uint32_t(hit1) << 1;
}

struct StackEntry {
  const BvhNode* node;
  float t_entry;
};
}  // namespace

Hit SahBvh::closest_hit(const Ray& ray, TraversalCounters& counters) const {
  Hit best;
  if (tree_.pairs.empty()) return best;
  const RayBoxQuery query(ray);
  const BvhNode* node = &tree_.root();
  float t_root;
  ++counters.boxes_tested;
  if (!intersect_box(node->box, query, ray.t_min, kInfinity, t_root)) return best;
  StackEntry stack[kMaxBinaryBvhDepth + 1];
  int top = 0;
  for (;;) {
    if (node->is_leaf()) {
      counters.triangles_tested += node->count;
      closest_in_leaf(ray, *node, best);
    } else {
      // Both children's boxes, up to the best hit: a box entered exactly at
      // best.t may still hold a lower-id triangle at the same distance.
      const BvhNodePair& pair = tree_.pairs[node->first];
      float t[2];
      const uint32_t hits = intersect_children(pair, query, ray.t_min, best.t, t);
      counters.boxes_tested += 2;
      if (hits == 3) {
        // The nearer first; the farther waits with its entry distance.
        const int nearer = t[1] < t[0] ? 1 : 0;
        stack[top++] = {&pair.child[1 - nearer], t[1 - nearer]};
        node = &pair.child[nearer];
        continue;
      }
      if (hits != 0) {
        node = &pair.child[hits >> 1];
        continue;
      }
    }
    // Early exit: a box that starts beyond the best hit holds nothing nearer.
    do {
      if (top == 0) return best;
      --top;
    } while (stack[top].t_entry > best.t);
    node = stack[top].node;
  }
}

bool SahBvh::occluded(const Ray& ray, TraversalCounters& counters) const {
  if (tree_.pairs.empty()) return false;
  const RayBoxQuery query(ray);
  const BvhNode* node = &tree_.root();
  float t_root;
  ++counters.boxes_tested;
  if (!intersect_box(node->box, query, ray.t_min, ray.t_max, t_root)) return false;
  const BvhNode* stack[kMaxBinaryBvhDepth + 1];
  int top = 0;
  for (;;) {
    if (node->is_leaf()) {
      counters.triangles_tested += node->count;
      if (any_in_leaf(ray, *node)) return true;
    } else {
      // Any hit will do. The farther child first: a shadow ray starts on a
      // surface, and the nearer child mostly holds that surface's neighbours,
      // which the ray leaves behind. On CornellBox-Water this tested 11% fewer
      // boxes and ran 15-25% faster than nearer-first.
      const BvhNodePair& pair = tree_.pairs[node->first];
      float t[2];
      const uint32_t hits = intersect_children(pair, query, ray.t_min, ray.t_max, t);
      counters.boxes_tested += 2;
      if (hits == 3) {
        const int farther = t[1] < t[0] ? 0 : 1;
        stack[top++] = &pair.child[1 - farther];
        node = &pair.child[farther];
        continue;
      }
      if (hits != 0) {
        node = &pair.child[hits >> 1];
        continue;
      }
    }
    if (top == 0) return false;
    node = stack[--top];
  }
}

AccelerationStats SahBvh::stats() const {
  AccelerationStats s;
  if (!tree_.pairs.empty()) s.nodes = 2 * tree_.pairs.size() - 1;  // pair 0 holds the root alone
  for (size_t p = 0; p < tree_.pairs.size(); ++p)
    for (int side = 0; side < (p == 0 ? 1 : 2); ++side) {
      const BvhNode& node = tree_.pairs[p].child[side];
      if (!node.is_leaf()) continue;
      ++s.leaves;
      s.max_leaf_triangles = std::max<size_t>(s.max_leaf_triangles, node.count);
    }
  s.triangle_references = tree_.triangle_order.size();
  s.depth = tree_.depth;
  s.depth_limit = depth_limit_;
  s.bytes = tree_.pairs.size() * sizeof(BvhNodePair) + rows_.size() * sizeof(float) +
            tree_.triangle_order.size() * sizeof(uint32_t);
  return s;
}

}  // namespace tracer
