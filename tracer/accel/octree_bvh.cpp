#include "tracer/accel/octree_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <memory>

#include "tracer/geometry/triangle_box_overlap.h"
#include "tracer/scene/distinct_triangles.h"

namespace tracer {

int auto_octree_depth(size_t triangles, int max_leaf_triangles) {
  const double per_leaf = double(std::max(max_leaf_triangles, 1));
  if (double(triangles) <= per_leaf) return 0;
  const int depth = int(std::ceil(std::log(double(triangles) / per_leaf) / std::log(4.0))) + 1;
  return std::clamp(depth, 1, kMaxOctreeDepth);
}

namespace {

// The tree as the recursion makes it, before it is laid out breadth-first.
// Each subtree depends only on its box and its parent's triangle list, so the
// parallel build cannot change it: the tasks share nothing they write.
struct BuildNode {
  Aabb box;     // the octree cell, unpadded
  Aabb bounds;  // what of the cell the triangles below can reach: see tighten()
  std::vector<uint32_t> triangles;
  std::vector<std::unique_ptr<BuildNode>> children;  // octant order, empty ones dropped
  int octant = 0;                                    // which octant of its parent's cell this is
  // Nodes plus leaf triangle references this subtree may hold (see subdivide()).
  size_t budget = 0;
};

struct BuildContext {
  const Scene& scene;
  const OctreeSettings& settings;
  int depth_limit;
  float min_box_edge;
  float margin;  // padding for the overlap test and the stored boxes
  // Runs the top parallel_task_depth levels' octants; the levels below run
  // sequentially, inside those tasks. The tasks write only their own
  // octant's slot, so the tree cannot depend on how they are scheduled.
  const Executor& executor;
};

Aabb octant(const Aabb& box, int index) {
  const glm::vec3 c = box.center();
  Aabb child;
  child.lo = {index & 1 ? c.x : box.lo.x, index & 2 ? c.y : box.lo.y, index & 4 ? c.z : box.lo.z};
  child.hi = {index & 1 ? box.hi.x : c.x, index & 2 ? box.hi.y : c.y, index & 4 ? box.hi.z : c.z};
  return child;
}

bool is_leaf(const BuildContext& ctx, const BuildNode& node, int depth) {
  const glm::vec3 e = node.box.extent();
  return depth >= ctx.depth_limit ||
         node.triangles.size() <= size_t(std::max(ctx.settings.max_leaf_triangles, 0)) ||
         std::max({e.x, e.y, e.z}) < ctx.min_box_edge;
}

// The cell clipped to the bounds of its triangles. Every point of a triangle
// inside the cell lies in both, so traversal may skip whatever else the cell
// holds: empty space in a wall's leaves, say. The octree itself (cells,
// triangle lists) is the report's; only the boxes the rays test are tighter.
void tighten(const BuildContext& ctx, BuildNode& node) {
  Aabb reach;
  if (node.children.empty()) {
    for (uint32_t id : node.triangles)
      for (int corner = 0; corner < 3; ++corner) reach.extend(ctx.scene.vertex(id, corner));
  } else {
    for (const auto& child : node.children) reach.extend(child->bounds);
  }
  const Aabb cell = node.box.padded(ctx.margin);
  node.bounds.lo = glm::max(reach.lo, cell.lo);
  node.bounds.hi = glm::min(reach.hi, cell.hi);
  // A triangle that only grazes the padded cell can leave an axis inverted.
  const glm::vec3 lo = glm::min(node.bounds.lo, node.bounds.hi);
  node.bounds.hi = glm::max(node.bounds.lo, node.bounds.hi);
  node.bounds.lo = lo;
}

// The triangles of `parent` that really overlap octant `index`; nullptr if none.
std::unique_ptr<BuildNode> classify(const BuildContext& ctx, const BuildNode& parent, int index) {
  auto child = std::make_unique<BuildNode>();
  child->box = octant(parent.box, index);
  child->octant = index;
  const Aabb test_box = child->box.padded(ctx.margin);
  for (uint32_t id : parent.triangles)
    if (triangle_overlaps_box(ctx.scene.vertex(id, 0), ctx.scene.vertex(id, 1),
                              ctx.scene.vertex(id, 2), test_box))
      child->triangles.push_back(id);
  if (child->triangles.empty()) return nullptr;
  return child;
}

// True when some cell within `levels` levels below `node` holds fewer of its
// triangles; `children` are node's classified octants.
bool separates_within(const BuildContext& ctx, const BuildNode& node,
                      const std::unique_ptr<BuildNode> (&children)[8], int levels) {
  int nonempty = 0;
  for (const auto& child : children) {
    if (!child) continue;
    ++nonempty;
    if (child->triangles.size() < node.triangles.size()) return true;
  }
  if (nonempty < 2) return true;  // one child: the cell shrinks, which is progress
  if (levels <= 1) return false;
  for (const auto& child : children) {
    if (!child) continue;
    std::unique_ptr<BuildNode> grandchildren[8];
    for (int i = 0; i < 8; ++i) grandchildren[i] = classify(ctx, *child, i);
    if (separates_within(ctx, node, grandchildren, levels - 1)) return true;
  }
  return false;
}

// Builds node's subtree; returns its cost (nodes plus leaf triangle
// references), which stays within node.budget.
size_t subdivide(const BuildContext& ctx, BuildNode& node, int depth) {
  const auto as_leaf = [&] {
    tighten(ctx, node);
    return 1 + node.triangles.size();
  };
  if (is_leaf(ctx, node, depth)) return as_leaf();
  const bool parallel =
      ctx.settings.build == BuildMode::parallel && depth < ctx.settings.parallel_task_depth;
  const SequentialExecutor sequential;
  const Executor& executor = parallel ? ctx.executor : sequential;
  std::unique_ptr<BuildNode> children[8];
  executor.for_each(0, 8, [&](size_t i) { children[i] = classify(ctx, node, int(i)); });

  // Splitting that separates nothing (copies of one triangle, a point) would
  // copy the whole list into every child, level after level. Look one level
  // further before giving up: triangles crossing at a cell's centre (a
  // diagonal, a fan) often part there.
  if (!separates_within(ctx, node, children, 2)) return as_leaf();

  // The size budget: a subtree costs one per node plus one per triangle
  // reference in its leaves, and the whole tree at most the root's budget
  // (kOctreeBudgetPerTriangle per triangle). A split whose children, each
  // left a leaf, would cost more than this node's budget leaves it a leaf.
  // Each child in octant order may use what its elder siblings left, less
  // what its younger ones need as leaves; so a tree that fits its budget is
  // built exactly as if there were none, and only trees that would grow far
  // beyond their triangles meet it (a fan's apex keeps every triangle at
  // every level).
  size_t as_leaves[8] = {};  // each child's cost as a leaf
  size_t least = 0;
  for (int i = 0; i < 8; ++i)
    if (children[i]) least += as_leaves[i] = 1 + children[i]->triangles.size();
  if (least > node.budget - 1) return as_leaf();
  size_t spare = node.budget - 1 - least;
  size_t costs[8] = {};
  if (parallel) {
    // Every child at once, each as if its elder siblings stayed leaves. A
    // subtree whose cost fits a smaller budget is the same tree under that
    // budget, so only a child that took more than its elders left must be
    // built again, in order: the same tree as the sequential build's.
    for (int i = 0; i < 8; ++i)
      if (children[i]) children[i]->budget = as_leaves[i] + spare;
    executor.for_each(0, 8, [&](size_t i) {
      if (children[i]) costs[i] = subdivide(ctx, *children[i], depth + 1);
    });
  }
  size_t cost = 1;
  for (int i = 0; i < 8; ++i) {
    if (!children[i]) continue;
    if (!parallel || costs[i] > as_leaves[i] + spare) {
      if (parallel) children[i] = classify(ctx, node, i);  // its triangles were moved down
      children[i]->budget = as_leaves[i] + spare;
      costs[i] = subdivide(ctx, *children[i], depth + 1);
    }
    spare -= costs[i] - as_leaves[i];
    cost += costs[i];
  }
  for (auto& child : children)
    if (child) node.children.push_back(std::move(child));
  tighten(ctx, node);
  // An inner node keeps no triangles: they all live in the leaves below.
  node.triangles.clear();
  node.triangles.shrink_to_fit();
  return cost;
}

}  // namespace

OctreeBvh::OctreeBvh(const Scene& scene, const OctreeSettings& settings, Intersector intersector) {
  std::vector<uint32_t> leaf_triangles;  // triangle ids, leaf by leaf
  // Exact copies would follow their original into every cell, and no split
  // parts them; they never change a hit (distinct_triangles.h).
  std::vector<uint32_t> distinct = distinct_triangles(scene);
  depth_limit_ = settings.bvh_depth < 0
                     ? auto_octree_depth(distinct.size(), settings.max_leaf_triangles)
                     : std::min(settings.bvh_depth, kMaxOctreeDepth);
  const Aabb bounds = scene.bounds();
  BuildNode root;
  if (!bounds.empty()) {
    root.box = bounds;
    const glm::vec3 e = bounds.extent();
    const glm::vec3 magnitude = glm::max(glm::abs(bounds.lo), glm::abs(bounds.hi));
    // Relative to both the size and the distance from the origin, so the
    // padding survives float rounding for scenes far from the origin.
    const float margin =
        1e-5f * (glm::length(e) + std::max({magnitude.x, magnitude.y, magnitude.z})) + 1e-30f;
    const float min_box_edge = std::max({e.x, e.y, e.z}) * settings.min_box_fraction;
    const Executor& executor = build_executor(settings.build);
    const BuildContext ctx{scene, settings, depth_limit_, min_box_edge, margin, executor};
    root.triangles = std::move(distinct);
    root.budget = kOctreeBudgetPerTriangle * (root.triangles.size() + 1);
    subdivide(ctx, root, 0);
    root_bounds_ = root.bounds.padded(margin);

    // Breadth-first layout: the children of a node are contiguous.
    struct Pending {
      const BuildNode* node;
      uint32_t depth;
    };
    std::vector<Pending> order{{&root, 0}};
    for (size_t i = 0; i < order.size(); ++i) {
      const auto [build, depth] = order[i];
      Node node;
      node.box = build->box.padded(margin);
      node.depth = depth;
      if (build->children.empty()) {
        node.is_leaf = 1;
        node.first = uint32_t(leaf_triangles.size());
        node.count = uint32_t(build->triangles.size());
        leaf_triangles.insert(leaf_triangles.end(), build->triangles.begin(),
                              build->triangles.end());
        depth_ = std::max(depth_, int(depth));
      } else {
        node.first = uint32_t(order.size());
        node.count = uint32_t(build->children.size());
        node.block = uint32_t(child_boxes_.size());
        ChildBoxes& boxes = child_boxes_.emplace_back();
        for (const auto& child : build->children) {
          boxes.set(child->octant, child->bounds.padded(margin));
          order.push_back({child.get(), depth + 1});
        }
      }
      nodes_.push_back(node);
    }
  }
  // The same v0, e1, e2 as every other structure, in the leaves' order.
  leaf_test_ = LeafTest<LeafTriangles>(
      scene, LeafTriangles(scene, std::move(leaf_triangles), settings.build), intersector);
}

namespace {
struct StackEntry {
  uint32_t node;
  float t_entry;
};
constexpr int kStackSize = 8 * kMaxOctreeDepth + 8;

// kFrontToBack[s][mask] has bit k set when lane k ^ s is set in mask: the lanes
// renumbered in front-to-back order for sign octant s.
constexpr auto kFrontToBack = [] {
  std::array<std::array<uint8_t, 256>, 8> table{};
  for (int s = 0; s < 8; ++s)
    for (int mask = 0; mask < 256; ++mask)
      for (int k = 0; k < 8; ++k)
        if (mask & (1 << (k ^ s))) table[s][mask] |= uint8_t(1 << k);
  return table;
}();

// Children are stored compactly in octant order: the child in `lane` is
// preceded by one child per occupied lower lane.
inline uint32_t child_rank(uint32_t occupied, int lane) {
  return uint32_t(__builtin_popcount(occupied & ((1u << lane) - 1)));
}
}  // namespace

template <class Visit>
[[gnu::always_inline]] inline Hit OctreeBvh::closest_hit_with(const Ray& ray,
                                                              TraversalCounters& counters,
                                                              Visit&& visit) const {
  if (!is_traceable(ray)) return {};

  Hit best;
  if (nodes_.empty()) return best;
  const RayBoxLanes<ChildBoxes::kWidth> query(ray);
  float t_root;
  ++counters.boxes_tested;
  if (!intersect_box(root_bounds_, query.scalar, ray.t_min, kInfinity, t_root)) return best;
  const LeafRay leaf_ray = leaf_test_.prepare(ray);
  const int sign_octant = query.scalar.sign_octant;
  StackEntry stack[kStackSize];
  int top = 0;
  stack[top++] = {0, t_root};
  while (top > 0) {
    const StackEntry entry = stack[--top];
    // Prune only boxes that start beyond the best hit: a box entered exactly
    // at best.t may still hold a lower-id triangle at the same distance.
    if (entry.t_entry > best.t) continue;
    visit(entry.node);
    const Node& node = nodes_[entry.node];
    if (node.is_leaf) {
      counters.triangles_tested += node.count;
      leaf_test_.closest(leaf_ray, node.first, node.count, best);
      continue;
    }
    // Children near to far. For a ray whose direction has sign bits s (bit i:
    // negative along axis i), visiting octants in the order k ^ s, k = 0..7,
    // is front to back (Revelles et al., "An efficient parametric algorithm
    // for octree traversal", WSCG 2000). Push the farthest first.
    const ChildBoxes& boxes = child_boxes_[node.block];
    float t_entry[ChildBoxes::kWidth];
    // Only occupied lanes: an empty lane's box never meets a finite ray, but a
    // NaN ray fails every compare that would reject it (fail closed).
    const uint32_t mask =
        intersect_box_lanes(boxes.lanes, query, ray.t_min, best.t, t_entry) & boxes.occupied;
    counters.boxes_tested += node.count;
    for (uint32_t order = kFrontToBack[sign_octant][mask]; order != 0;) {
      const int k = 31 - __builtin_clz(order);  // the farthest left
      order &= ~(1u << k);
      const int lane = k ^ sign_octant;
      stack[top++] = {node.first + child_rank(boxes.occupied, lane), t_entry[lane]};
    }
  }
  return best;
}

template <class Visit>
[[gnu::always_inline]] inline bool OctreeBvh::occluded_with(const Ray& ray,
                                                            TraversalCounters& counters,
                                                            Visit&& visit) const {
  if (!is_traceable(ray)) return false;

  if (nodes_.empty()) return false;
  const RayBoxLanes<ChildBoxes::kWidth> query(ray);
  float t_root;
  ++counters.boxes_tested;
  if (!intersect_box(root_bounds_, query.scalar, ray.t_min, ray.t_max, t_root)) return false;
  const LeafRay leaf_ray = leaf_test_.prepare(ray);
  uint32_t stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const uint32_t index = stack[--top];
    visit(index);
    const Node& node = nodes_[index];
    if (node.is_leaf) {
      counters.triangles_tested += node.count;
      if (leaf_test_.any(leaf_ray, node.first, node.count)) return true;
      continue;
    }
    // Any order will do for a yes/no answer: push every child the ray enters.
    float t_entry[ChildBoxes::kWidth];
    const uint32_t occupied = child_boxes_[node.block].occupied;
    uint32_t mask =  // only occupied lanes, as in closest_hit
        intersect_box_lanes(child_boxes_[node.block].lanes, query, ray.t_min, ray.t_max, t_entry) &
        occupied;
    counters.boxes_tested += node.count;
    for (; mask != 0; mask &= mask - 1)
      stack[top++] = node.first + child_rank(occupied, __builtin_ctz(mask));
  }
  return false;
}

Hit OctreeBvh::closest_hit(const Ray& ray, TraversalCounters& counters) const {
  return closest_hit_with(ray, counters, [](uint32_t) {});
}

bool OctreeBvh::occluded(const Ray& ray, TraversalCounters& counters) const {
  return occluded_with(ray, counters, [](uint32_t) {});
}

Hit OctreeBvh::closest_hit_visiting(const Ray& ray, TraversalCounters& counters,
                                    VisitedBoxes& visited) const {
  return closest_hit_with(ray, counters, [&](uint32_t node) { visited.push_back(node); });
}

bool OctreeBvh::occluded_visiting(const Ray& ray, TraversalCounters& counters,
                                  VisitedBoxes& visited) const {
  return occluded_with(ray, counters, [&](uint32_t node) { visited.push_back(node); });
}

TreeBoxes OctreeBvh::tree_boxes() const {
  TreeBoxes out;
  if (nodes_.empty()) return out;
  out.boxes.resize(nodes_.size());
  out.leaf_triangles = leaf_triangles();
  out.boxes[0].box = root_bounds_;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Node& node = nodes_[i];
    TreeBox& box = out.boxes[i];
    box.depth = int(node.depth);
    if (node.is_leaf) {
      box.first_triangle = node.first;
      box.triangle_count = node.count;
      continue;
    }
    // Child k is the k-th occupied lane of the node's child boxes.
    const ChildBoxes& lanes = child_boxes_[node.block];
    uint32_t child = node.first;
    for (int lane = 0; lane < ChildBoxes::kWidth; ++lane) {
      if (!(lanes.occupied & (1u << lane))) continue;
      TreeBox& c = out.boxes[child++];
      c.parent = uint32_t(i);
      for (int axis = 0; axis < 3; ++axis) {
        c.box.lo[axis] = lanes.lanes.lo[axis][lane];
        c.box.hi[axis] = lanes.lanes.hi[axis][lane];
      }
    }
  }
  return out;
}

AccelStats OctreeBvh::stats() const {
  AccelStats s;
  s.nodes = nodes_.size();
  for (const Node& node : nodes_) {
    if (!node.is_leaf) continue;
    ++s.leaves;
    s.max_leaf_triangles = std::max<size_t>(s.max_leaf_triangles, node.count);
  }
  s.triangle_references = leaf_triangles().size();
  s.depth = depth_;
  s.depth_limit = depth_limit_;
  s.bytes =
      nodes_.size() * sizeof(Node) + child_boxes_.size() * sizeof(ChildBoxes) + leaf_test_.bytes();
  return s;
}

}  // namespace tracer
