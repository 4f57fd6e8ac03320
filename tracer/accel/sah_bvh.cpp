#include "tracer/accel/sah_bvh.h"

#include <algorithm>

namespace tracer {

SahBvh::SahBvh(const Scene& scene, const BinnedSahBuilder::Config& config, Intersector intersector)
    : tree_(BinnedSahBuilder(config).build(scene)),
      leaf_test_(scene, LeafTriangles(scene, tree_.triangle_order, config.build), intersector),
      depth_limit_(BinnedSahBuilder(config).depth_limit()) {}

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

template <class Visit>
[[gnu::always_inline]] inline Hit SahBvh::closest_hit_with(const Ray& ray,
                                                           TraversalCounters& counters,
                                                           Visit&& visit) const {
  if (!is_traceable(ray)) return {};

  Hit best;
  if (tree_.pairs.empty()) return best;
  const RayBoxQuery query(ray);
  const BvhNode* node = &tree_.root();
  float t_root;
  ++counters.boxes_tested;
  if (!intersect_box(node->box, query, ray.t_min, kInfinity, t_root)) return best;
  const LeafRay leaf_ray = leaf_test_.prepare(ray);
  StackEntry stack[kMaxBinaryBvhDepth + 1];
  int top = 0;
  for (;;) {
    visit(node);
    if (node->is_leaf()) {
      counters.triangles_tested += node->count;
      leaf_test_.closest(leaf_ray, node->first, node->count, best);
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

template <class Visit>
[[gnu::always_inline]] inline bool SahBvh::occluded_with(const Ray& ray,
                                                         TraversalCounters& counters,
                                                         Visit&& visit) const {
  if (!is_traceable(ray)) return false;

  if (tree_.pairs.empty()) return false;
  const RayBoxQuery query(ray);
  const BvhNode* node = &tree_.root();
  float t_root;
  ++counters.boxes_tested;
  if (!intersect_box(node->box, query, ray.t_min, ray.t_max, t_root)) return false;
  const LeafRay leaf_ray = leaf_test_.prepare(ray);
  const BvhNode* stack[kMaxBinaryBvhDepth + 1];
  int top = 0;
  for (;;) {
    visit(node);
    if (node->is_leaf()) {
      counters.triangles_tested += node->count;
      if (leaf_test_.any(leaf_ray, node->first, node->count)) return true;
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

Hit SahBvh::closest_hit(const Ray& ray, TraversalCounters& counters) const {
  return closest_hit_with(ray, counters, [](const BvhNode*) {});
}

bool SahBvh::occluded(const Ray& ray, TraversalCounters& counters) const {
  return occluded_with(ray, counters, [](const BvhNode*) {});
}

Hit SahBvh::closest_hit_visiting(const Ray& ray, TraversalCounters& counters,
                                 VisitedBoxes& visited) const {
  return closest_hit_with(ray, counters,
                          [&](const BvhNode* node) { visited.push_back(box_index(node)); });
}

bool SahBvh::occluded_visiting(const Ray& ray, TraversalCounters& counters,
                               VisitedBoxes& visited) const {
  return occluded_with(ray, counters,
                       [&](const BvhNode* node) { visited.push_back(box_index(node)); });
}

uint32_t SahBvh::box_index(const BvhNode* node) const {
  const auto slot = uint32_t(node - &tree_.pairs[0].child[0]);  // 2 * pair + side
  return slot == 0 ? 0 : slot - 1;
}

TreeBoxes SahBvh::tree_boxes() const {
  TreeBoxes out;
  if (tree_.pairs.empty()) return out;
  out.boxes.resize(2 * tree_.pairs.size() - 1);
  out.leaf_triangles = tree_.triangle_order;
  // Parents before children: the root, then each inner node's pair.
  std::vector<const BvhNode*> pending{&tree_.root()};
  while (!pending.empty()) {
    const BvhNode* node = pending.back();
    pending.pop_back();
    const uint32_t index = box_index(node);
    TreeBox& box = out.boxes[index];
    box.box = node->box;
    if (node->is_leaf()) {
      box.first_triangle = node->first;
      box.triangle_count = node->count;
      continue;
    }
    for (const BvhNode& child : tree_.pairs[node->first].child) {
      TreeBox& c = out.boxes[box_index(&child)];
      c.parent = index;
      c.depth = box.depth + 1;
      pending.push_back(&child);
    }
  }
  return out;
}

AccelStats SahBvh::stats() const {
  AccelStats s;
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
  // The tree's own copy of the triangle order counts too: same_tree() reads it.
  s.bytes = tree_.pairs.size() * sizeof(BvhNodePair) + leaf_test_.bytes() +
            tree_.triangle_order.size() * sizeof(uint32_t);
  return s;
}

}  // namespace tracer
