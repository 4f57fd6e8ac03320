#include "tracer/accel/binned_sah_builder.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <memory>
#include <utility>

#include "tracer/scene/distinct_triangles.h"

namespace tracer {
namespace {

inline constexpr int kMaxBins = 32;
// Nodes this big are binned in two halves, by two threads on a parallel
// executor (the root alone would otherwise keep one core idle for a tenth of
// the build).
inline constexpr size_t kParallelBinningTriangles = 1u << 17;
// Nodes this big are binned into two sets of bins (Build::bin_range).
inline constexpr size_t kTwoBinSetsTriangles = 64;

// One triangle as the build sees it: its bounds and its id, 32 bytes, moved
// in place as nodes are partitioned (cheaper than chasing ids into the scene).
// The upper corner is stored negated, so one 8-wide min grows a box by a
// triangle (Embree's trick): min(-a, -b) = -max(a, b), and negation is exact.
struct alignas(32) TriangleRef {
  float lo[3];
  uint32_t id;
  float negated_hi[3];
  uint32_t shape = 0;  // Scene::triangles[id].shape, for shape splits
};
static_assert(sizeof(TriangleRef) == 32);

// A box in one AVX register, [lo | -hi] (lanes 3 and 7 are ignored): the
// build's inner loops do nothing but grow boxes, one min each.
// Not initialised by default, so arrays of bins cost nothing to declare.
struct Box4 {
  __m256 v;

  static Box4 empty() { return {_mm256_set1_ps(kInfinity)}; }

  void extend(__m256 box) { v = _mm256_min_ps(v, box); }
  void extend(const Box4& box) { extend(box.v); }
  __m128 lo() const { return _mm256_castps256_ps128(v); }
  __m128 hi() const { return _mm_xor_ps(_mm256_extractf128_ps(v, 1), _mm_set1_ps(-0.0f)); }
  // Half the surface area: SAH only compares ratios. The scalar formula's
  // operations in its order, (x y + y z) + z x, three lanes at once.
  float half_area() const {
    const __m128 e = _mm_sub_ps(hi(), lo());
    const __m128 rotated = _mm_shuffle_ps(e, e, _MM_SHUFFLE(3, 0, 2, 1));      // y z x
    const __m128 products = _mm_mul_ps(e, rotated);                            // xy yz zx
    const __m128 sum = _mm_add_ss(products, _mm_movehdup_ps(products));        // xy + yz
    return _mm_cvtss_f32(_mm_add_ss(sum, _mm_movehl_ps(products, products)));  // + zx
  }
  Aabb to_aabb() const {
    alignas(16) float l[4], h[4];
    _mm_store_ps(l, lo());
    _mm_store_ps(h, hi());
    return {{l[0], l[1], l[2]}, {h[0], h[1], h[2]}};
  }
};

inline __m256 load_box(const TriangleRef& ref) {
  return _mm256_load_ps(reinterpret_cast<const float*>(&ref));
}
// Twice the centroid as a box of one point, [c | -c]: lo + hi = lo - (-hi)
// exactly, the same ordering as the centroid with one multiply fewer. Lanes
// 3 and 7 are cleared so the id's bits never enter float arithmetic.
inline __m256 doubled_centroid(const TriangleRef& ref) {
  const __m256 box = load_box(ref);
  const __m256 swapped = _mm256_permute2f128_ps(box, box, 0x01);  // [-hi | lo]
  return _mm256_blend_ps(_mm256_sub_ps(box, swapped), _mm256_setzero_ps(), 0x88);
}

// A node before it is placed: its triangles refs[begin, end), their bounds and
// the bounds of their doubled centroids.
struct NodeInput {
  size_t begin = 0;
  size_t end = 0;
  Box4 bounds = Box4::empty();
  Box4 centroids = Box4::empty();
  int depth = 0;
  bool one_shape = false;  // known to hold triangles of one shape only: no shape split
  size_t size() const { return end - begin; }
};

// Where the centroid bounds put a triangle on each axis: bin
// floor(bins * (c - lo) / (hi - lo)), scaled by (1 - 1e-6) so the largest
// centroid lands in the last bin (Wald 2007, section 3.2). Binning and
// partitioning both use bin_of(), so they agree on every triangle.
struct Binning {
  __m128 origin;
  __m128 scale;
  __m128i last_bin;

  Binning(const Box4& centroids, int bins) : origin(centroids.lo()) {
    alignas(16) float extent[4], s[4];
    _mm_store_ps(extent, _mm_sub_ps(centroids.hi(), centroids.lo()));
    for (int axis = 0; axis < 4; ++axis) {
      const float k =
          axis < 3 && extent[axis] > 0.0f ? float(bins) * (1.0f - 1e-6f) / extent[axis] : 0.0f;
      s[axis] = std::isfinite(k) ? k : 0.0f;  // a denormal extent: one bin, no split there
    }
    scale = _mm_load_ps(s);
    last_bin = _mm_set1_epi32(bins - 1);
  }
  // centroid: doubled_centroid() of the triangle.
  __m128i bin_of(__m256 centroid) const {
    const __m128 k = _mm_mul_ps(_mm_sub_ps(_mm256_castps256_ps128(centroid), origin), scale);
    const __m128i bin = _mm_cvttps_epi32(k);
    return _mm_max_epi32(_mm_setzero_si128(), _mm_min_epi32(bin, last_bin));
  }
};

// A split that keeps whole shapes together (an object split over shapes
// rather than triangles): where a dense mesh sits among a scene's big
// triangles, a triangle-centroid split mixes the two, and the big triangles'
// boxes then cover the dense mesh's subtrees, so every ray passing near it
// pays for them. Tried on nodes of at least kShapeSplitTriangles holding at
// most kMaxSplitShapes shapes; SAH picks it only where it costs less.
inline constexpr size_t kShapeSplitTriangles = 4096;
inline constexpr int kMaxSplitShapes = 64;

struct ShapeSplit {
  bool valid = false;
  float cost = kInfinity;
  int shape_count = 0;
  uint32_t shapes[kMaxSplitShapes];  // the node's shapes, in order of first appearance
  uint64_t left = 0;                 // bit i: shapes[i] goes left
  Box4 left_bounds = Box4::empty();
  Box4 right_bounds = Box4::empty();

  // Index of `shape` in shapes[], or -1; `hint` caches the last answer (a
  // node's triangles come in runs of one shape).
  int find(uint32_t shape, int& hint) const {
    if (hint >= 0 && shapes[hint] == shape) return hint;
    for (int i = 0; i < shape_count; ++i)
      if (shapes[i] == shape) return hint = i;
    return -1;
  }
};

struct Split {
  bool valid = false;
  int axis = 0;
  int last_left_bin = 0;  // bins 0..last_left_bin go left
  float cost = kInfinity;
  Box4 left_bounds = Box4::empty();
  Box4 right_bounds = Box4::empty();
};

// A subtree laid out depth-first in its own vector (see the header).
struct Chunk {
  struct Link {
    uint32_t pair;  // where the linked chunk's root goes: pairs[pair].child[side]
    int side;
    std::unique_ptr<Chunk> chunk;
  };
  HugePageVector<BvhNodePair> pairs;
  BvhNode root;                // its `first` indexes this chunk's pairs until joined
  std::vector<Link> children;  // chunks started from this one, in depth-first order
  int depth = 0;               // deepest leaf
  uint32_t base = 0;           // first pair in the joined tree
};

class Build {
 public:
  Build(const BinnedSahBuilder::Config& config, int depth_limit, HugePageVector<TriangleRef>& refs,
        float margin, const Executor& executor)
      : config_(config),
        depth_limit_(depth_limit),
        bins_(std::clamp(config.bin_count, 2, kMaxBins)),
        refs_(refs),
        margin_(margin),
        executor_(executor) {}

  void build_chunk(Chunk& chunk, const NodeInput& input) {
    chunk.pairs.reserve(chunk.pairs.size() + input.size() / 4 + 1);  // leaves hold about 4-8
    chunk.root = build_node(chunk, input);
  }

 private:
  BvhNode build_node(Chunk& chunk, const NodeInput& node) {
    const size_t n = node.size();
    bool leaf = n <= 1 || node.depth >= depth_limit_;
    Split split;
    if (!leaf) {
      const bool may_be_leaf = n <= size_t(std::max(config_.max_leaf_triangles, 1));
      // Every split costs traversal_cost plus something not negative, so a
      // node whose triangles cost no more is a leaf whatever the bins say:
      // no need to bin it (a third of the nodes binned on a big mesh).
      const float leaf_cost = config_.triangle_cost * float(n);
      if (may_be_leaf && config_.triangle_cost >= 0.0f && leaf_cost <= config_.traversal_cost) {
        leaf = true;
      } else {
        split = find_split(node);
        leaf = may_be_leaf && (!split.valid || leaf_cost <= split.cost);
      }
    }
    if (leaf) {
      chunk.depth = std::max(chunk.depth, node.depth);
      return {node.bounds.to_aabb().padded(margin_), uint32_t(node.begin), uint32_t(n)};
    }
    NodeInput children[2];
    ShapeSplit by_shape;
    if (n >= kShapeSplitTriangles && !node.one_shape) by_shape = find_shape_split(node);
    if (by_shape.valid && by_shape.cost < split.cost) {
      int hint = -1;
      partition_by(
          node,
          [&](const TriangleRef& ref, __m256) {
            return ((by_shape.left >> by_shape.find(ref.shape, hint)) & 1u) != 0;
          },
          by_shape.left_bounds, by_shape.right_bounds, children);
    } else if (split.valid) {
      partition(node, split, children);
    } else {
      split_in_order(node, children);  // every centroid in one bin: no SAH split exists
    }
    const bool one_shape = node.one_shape || by_shape.shape_count == 1;
    children[0].one_shape = children[1].one_shape = one_shape;

    const uint32_t pair = uint32_t(chunk.pairs.size());
    chunk.pairs.emplace_back();
    BvhNode built[2];
    if (starts_chunk(children[0])) {
      // The left chunk and the right side at once: they write disjoint
      // ranges of refs_ and different chunks. The left link is made first,
      // so the links keep their depth-first order.
      Chunk* left = link(chunk, pair, 0);
      executor_.invoke_both([&] { build_chunk(*left, children[0]); },
                            [&] { built[1] = build_child(chunk, pair, 1, children[1]); });
    } else {
      built[0] = build_child(chunk, pair, 0, children[0]);
      built[1] = build_child(chunk, pair, 1, children[1]);
    }
    chunk.pairs[pair] = {{built[0], built[1]}};  // linked children are filled in when joined
    return {node.bounds.to_aabb().padded(margin_), pair, 0};
  }

  // A child big enough starts a chunk of its own, linked from pairs[pair]
  // and filled in when the chunks are joined (an empty node until then); a
  // smaller one goes on in this chunk.
  BvhNode build_child(Chunk& chunk, uint32_t pair, int side, const NodeInput& child) {
    if (!starts_chunk(child)) return build_node(chunk, child);
    build_chunk(*link(chunk, pair, side), child);
    return {};
  }

  static Chunk* link(Chunk& chunk, uint32_t pair, int side) {
    return chunk.children.emplace_back(pair, side, std::make_unique<Chunk>()).chunk.get();
  }

  bool starts_chunk(const NodeInput& node) const {
    return node.size() >= config_.min_chunk_triangles && node.depth <= config_.max_chunk_depth;
  }

  // Fewer bins for small nodes: a bin per triangle or two already finds
  // about every useful border, and clearing 3 x 32 bins would cost more than
  // binning 8 triangles.
  int bins_for(size_t triangles) const {
    return std::clamp(int(triangles / 2), std::min(8, bins_), bins_);
  }

  // Every triangle of refs_[begin, end) grows its bin's box and count on each axis.
  struct Bins {
    Box4 bounds[3][kMaxBins];
    uint32_t counts[3][kMaxBins];
  };
  static void clear(Bins& bins_out, int bins) {
    for (int axis = 0; axis < 3; ++axis)
      for (int b = 0; b < bins; ++b) {
        bins_out.bounds[axis][b] = Box4::empty();
        bins_out.counts[axis][b] = 0;
      }
  }
  static void merge(Bins& into, const Bins& from, int bins) {
    for (int axis = 0; axis < 3; ++axis)
      for (int b = 0; b < bins; ++b) {
        into.bounds[axis][b].extend(from.bounds[axis][b]);
        into.counts[axis][b] += from.counts[axis][b];
      }
  }
  void bin_one(const Binning& binning, const TriangleRef& ref, Bins& out) const {
    alignas(16) int32_t bin[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(bin), binning.bin_of(doubled_centroid(ref)));
    const __m256 box = load_box(ref);
    for (int axis = 0; axis < 3; ++axis) {
      out.bounds[axis][bin[axis]].extend(box);
      ++out.counts[axis][bin[axis]];
    }
  }
  // Neighbouring triangles of a mesh mostly fall in the same bins, so one
  // set of bins makes each update wait for the last one's store: the even
  // and the odd triangles go to two sets, merged at the end (min and sums do
  // not depend on the order, so the bins are the same).
  void bin_range(const Binning& binning, int bins, size_t begin, size_t end, Bins& out) const {
    clear(out, bins);
    if (end - begin < kTwoBinSetsTriangles) {
      for (size_t i = begin; i < end; ++i) bin_one(binning, refs_[i], out);
      return;
    }
    Bins odd;
    clear(odd, bins);
    size_t i = begin;
    for (; i + 1 < end; i += 2) {
      bin_one(binning, refs_[i], out);
      bin_one(binning, refs_[i + 1], odd);
    }
    if (i < end) bin_one(binning, refs_[i], out);
    merge(out, odd, bins);
  }

  // The top nodes of a big scene: two halves, at once on a parallel
  // executor, then merged (min and counts do not depend on the order). Out
  // of line, so find_split() stays small enough to inline into build_node().
  [[gnu::noinline]] void bin_in_halves(const Binning& binning, int bins, const NodeInput& node,
                                       Bins& out) const {
    clear(out, bins);
    out = executor_.reduce(
        node.begin, node.end, (node.size() + 1) / 2, out,
        [&](size_t begin, size_t end) {
          Bins half;
          bin_range(binning, bins, begin, end, half);
          return half;
        },
        [&](Bins into, const Bins& from) {
          merge(into, from, bins);
          return into;
        });
  }

  Split find_split(const NodeInput& node) const {
    const int bins = bins_for(node.size());
    const Binning binning(node.centroids, bins);
    Bins all;
    if (node.size() < kParallelBinningTriangles)
      bin_range(binning, bins, node.begin, node.end, all);
    else
      bin_in_halves(binning, bins, node, all);
    const auto& bin_bounds = all.bounds;
    const auto& bin_counts = all.counts;
    // Sweep each axis from the right, then from the left, and cost every
    // border: traversal + triangle * (area_L * n_L + area_R * n_R) / area.
    Split best;
    const float to_probability = config_.triangle_cost / node.bounds.half_area();
    for (int axis = 0; axis < 3; ++axis) {
      float right_area[kMaxBins];
      uint32_t right_count[kMaxBins];
      Box4 right_box[kMaxBins];
      Box4 grow = Box4::empty();
      uint32_t count = 0;
      for (int b = bins - 1; b > 0; --b) {
        grow.extend(bin_bounds[axis][b]);
        count += bin_counts[axis][b];
        right_box[b - 1] = grow;
        right_area[b - 1] = grow.half_area();
        right_count[b - 1] = count;
      }
      grow = Box4::empty();
      count = 0;
      for (int b = 0; b < bins - 1; ++b) {
        grow.extend(bin_bounds[axis][b]);
        count += bin_counts[axis][b];
        if (count == 0 || right_count[b] == 0) continue;
        const float cost =
            config_.traversal_cost + to_probability * (grow.half_area() * float(count) +
                                                       right_area[b] * float(right_count[b]));
        if (cost < best.cost) {
          best = {true, axis, b, cost, grow, right_box[b]};
        }
      }
    }
    // A node of zero area (its triangles on one line or point) costs NaN at
    // every border, so no split is valid: split_in_order() halves it if it must.
    return best;
  }

  // Hoare partition by bin, growing each side's centroid bounds on the way.
  void partition(const NodeInput& node, const Split& split, NodeInput (&children)[2]) const {
    const Binning binning(node.centroids, bins_for(node.size()));
    const auto goes_left = [&](const TriangleRef&, __m256 centroid) {
      alignas(16) int32_t bin[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(bin), binning.bin_of(centroid));
      return bin[split.axis] <= split.last_left_bin;
    };
    partition_by(node, goes_left, split.left_bounds, split.right_bounds, children);
  }

  template <class GoesLeft>
  void partition_by(const NodeInput& node, GoesLeft goes_left, const Box4& left_bounds,
                    const Box4& right_bounds, NodeInput (&children)[2]) const {
    Box4 left_centroids = Box4::empty(), right_centroids = Box4::empty();
    size_t i = node.begin, j = node.end;
    for (;;) {
      __m256 left = _mm256_setzero_ps(), right = _mm256_setzero_ps();
      while (i < j && goes_left(refs_[i], left = doubled_centroid(refs_[i]))) {
        left_centroids.extend(left);
        ++i;
      }
      while (i < j && !goes_left(refs_[j - 1], right = doubled_centroid(refs_[j - 1]))) {
        right_centroids.extend(right);
        --j;
      }
      if (i >= j) break;
      // refs_[i] goes right and refs_[j - 1] left: swap them.
      std::swap(refs_[i], refs_[j - 1]);
      left_centroids.extend(right);
      right_centroids.extend(left);
      ++i;
      --j;
    }
    children[0] = {node.begin, i, left_bounds, left_centroids, node.depth + 1};
    children[1] = {i, node.end, right_bounds, right_centroids, node.depth + 1};
  }

  // The cheapest split of the node's shapes into two groups, each shape
  // whole: the shapes sorted by box centroid on each axis (ties by shape
  // index) and every border costed as find_split() costs a bin border.
  ShapeSplit find_shape_split(const NodeInput& node) const {
    ShapeSplit out;
    Box4 bounds[kMaxSplitShapes];
    uint32_t counts[kMaxSplitShapes];
    int hint = -1;
    for (size_t i = node.begin; i < node.end; ++i) {
      const TriangleRef& ref = refs_[i];
      int k = out.find(ref.shape, hint);
      if (k < 0) {
        if (out.shape_count == kMaxSplitShapes) return ShapeSplit{};  // too many to try
        k = hint = out.shape_count++;
        out.shapes[k] = ref.shape;
        bounds[k] = Box4::empty();
        counts[k] = 0;
      }
      bounds[k].extend(load_box(ref));
      ++counts[k];
    }
    if (out.shape_count < 2) return out;  // not valid; shape_count says why
    const float to_probability = config_.triangle_cost / node.bounds.half_area();
    const int m = out.shape_count;
    for (int axis = 0; axis < 3; ++axis) {
      // Doubled centroid of each shape's box on this axis: lo - (-hi).
      float centre[kMaxSplitShapes];
      int order[kMaxSplitShapes];
      for (int k = 0; k < m; ++k) {
        alignas(32) float v[8];
        _mm256_store_ps(v, bounds[k].v);
        centre[k] = v[axis] - v[4 + axis];
        order[k] = k;
      }
      std::sort(order, order + m, [&](int a, int b) {
        return centre[a] < centre[b] || (centre[a] == centre[b] && out.shapes[a] < out.shapes[b]);
      });
      Box4 right_box[kMaxSplitShapes];
      uint32_t right_count[kMaxSplitShapes];
      Box4 grow = Box4::empty();
      uint32_t count = 0;
      for (int r = m - 1; r > 0; --r) {
        grow.extend(bounds[order[r]]);
        count += counts[order[r]];
        right_box[r - 1] = grow;
        right_count[r - 1] = count;
      }
      grow = Box4::empty();
      count = 0;
      uint64_t left = 0;
      for (int r = 0; r < m - 1; ++r) {
        grow.extend(bounds[order[r]]);
        count += counts[order[r]];
        left |= uint64_t(1) << order[r];
        const float cost = config_.traversal_cost +
                           to_probability * (grow.half_area() * float(count) +
                                             right_box[r].half_area() * float(right_count[r]));
        if (cost < out.cost) {
          out.valid = true;
          out.cost = cost;
          out.left = left;
          out.left_bounds = grow;
          out.right_bounds = right_box[r];
        }
      }
    }
    return out;
  }

  // Halves in their current order, for triangles SAH cannot tell apart.
  void split_in_order(const NodeInput& node, NodeInput (&children)[2]) const {
    const size_t middle = node.begin + node.size() / 2;
    const size_t ranges[3] = {node.begin, middle, node.end};
    for (int side = 0; side < 2; ++side) {
      NodeInput& child = children[side];
      child = {ranges[side], ranges[side + 1], Box4::empty(), Box4::empty(), node.depth + 1};
      for (size_t i = child.begin; i < child.end; ++i) {
        child.bounds.extend(load_box(refs_[i]));
        child.centroids.extend(doubled_centroid(refs_[i]));
      }
    }
  }

  const BinnedSahBuilder::Config& config_;
  const int depth_limit_;
  const int bins_;
  HugePageVector<TriangleRef>& refs_;
  const float margin_;
  const Executor& executor_;
};

// Depth-first over the chunk tree: each chunk's first pair in the joined tree.
void place_chunks(Chunk& chunk, uint32_t& next_pair, std::vector<Chunk*>& order) {
  chunk.base = next_pair;
  next_pair += uint32_t(chunk.pairs.size());
  order.push_back(&chunk);
  for (Chunk::Link& link : chunk.children) place_chunks(*link.chunk, next_pair, order);
}

BvhNode rebased(BvhNode node, uint32_t base) {
  if (!node.is_leaf()) node.first += base;  // leaves index triangles, which never move
  return node;
}

}  // namespace

int BinnedSahBuilder::depth_limit() const {
  return config_.bvh_depth < 0 ? kMaxBinaryBvhDepth
                               : std::min(config_.bvh_depth, kMaxBinaryBvhDepth);
}

BinaryBvh BinnedSahBuilder::build(const Scene& scene) const {
  return build(scene, build_executor(config_.build));
}

BinaryBvh BinnedSahBuilder::build(const Scene& scene, const Executor& executor) const {
  BinaryBvh tree;
  HugePageVector<TriangleRef> refs;
  refs.reserve(scene.triangle_count());
  NodeInput root;
  // Exact copies never change a hit and no split parts them (distinct_triangles.h).
  for (uint32_t id : distinct_triangles(scene)) {
    const glm::vec3 a = scene.vertex(id, 0), b = scene.vertex(id, 1), c = scene.vertex(id, 2);
    // Checked on the corners: min and max would drop a NaN silently.
    const auto finite = [](const glm::vec3& p) {
      return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    };
    if (!(finite(a) && finite(b) && finite(c))) continue;
    const glm::vec3 lo = glm::min(glm::min(a, b), c), hi = glm::max(glm::max(a, b), c);
    refs.push_back({{lo.x, lo.y, lo.z}, id, {-hi.x, -hi.y, -hi.z}, scene.triangles[id].shape});
    const TriangleRef& ref = refs.back();
    root.bounds.extend(load_box(ref));
    root.centroids.extend(doubled_centroid(ref));
  }
  if (refs.empty()) return tree;
  root.end = refs.size();

  // Padding relative to both the size and the distance from the origin, as
  // the octree's, so a box still holds its triangles after the slab test's
  // rounding (a flat wall would otherwise give a zero-width box).
  const Aabb bounds = root.bounds.to_aabb();
  const glm::vec3 magnitude = glm::max(glm::abs(bounds.lo), glm::abs(bounds.hi));
  const float margin =
      1e-5f * (glm::length(bounds.extent()) + std::max({magnitude.x, magnitude.y, magnitude.z})) +
      1e-30f;

  Chunk top;
  top.pairs.emplace_back();  // pair 0: the root alone
  Build(config_, depth_limit(), refs, margin, executor).build_chunk(top, root);
  top.pairs[0].child[0] = top.root;
  top.pairs[0].child[1] = BvhNode{};

  // Join the chunks depth-first; each chunk's inner nodes move by its base.
  std::vector<Chunk*> order;
  uint32_t pair_count = 0;
  place_chunks(top, pair_count, order);
  tree.depth = top.depth;
  if (order.size() == 1) {  // one chunk: already laid out
    tree.pairs = std::move(top.pairs);
    order.clear();
  }
  tree.pairs.resize(pair_count);
  for (Chunk* chunk : order) {
    BvhNodePair* out = tree.pairs.data() + chunk->base;
    for (size_t p = 0; p < chunk->pairs.size(); ++p)
      for (int side = 0; side < 2; ++side)
        out[p].child[side] = rebased(chunk->pairs[p].child[side], chunk->base);
    for (const Chunk::Link& link : chunk->children)
      out[link.pair].child[link.side] = rebased(link.chunk->root, link.chunk->base);
    tree.depth = std::max(tree.depth, chunk->depth);
  }
  tree.triangle_order.resize(refs.size());
  for (size_t i = 0; i < refs.size(); ++i) tree.triangle_order[i] = refs[i].id;
  return tree;
}

}  // namespace tracer
