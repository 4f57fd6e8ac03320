#pragma once
// Binned SAH build of a binary BVH (Wald, "On fast construction of SAH-based
// bounding volume hierarchies", IEEE Symposium on Interactive Ray Tracing
// 2007): each node's triangles are binned by centroid on all three axes, the
// surface area heuristic is evaluated at every bin border, and the cheapest
// border splits the node, unless a leaf is cheaper.
//
// The parallel build gives the sequential tree, node for node: the tree is
// cut into chunks (subtrees of at least min_chunk_triangles starting at most
// max_chunk_depth deep) by a rule that reads no thread count, each chunk is
// laid out depth-first in its own vector, and the chunks are joined in
// depth-first order on one thread. The executor only decides which chunks
// run at once; every decision inside a chunk is a pure function of its
// triangles.
#include <cstddef>

#include "tracer/accel/build_mode.h"
#include "tracer/accel/bvh_node.h"
#include "tracer/scene/scene.h"

namespace tracer {

// The deepest a binary BVH gets: the traversal's stack holds one entry per level.
inline constexpr int kMaxBinaryBvhDepth = 64;

class BinnedSahBuilder {
 public:
  struct Config {
    int max_leaf_triangles = 8;  // more than this is split even where SAH says leaf
    int bvh_depth = -1;          // depth limit; -1: as deep as SAH wants (up to kMaxBinaryBvhDepth)
    int bin_count = 32;          // Wald 2007 uses 16; 32 gave 5-10% faster frames here
    // SAH cost of visiting a node (two box tests) and of one triangle test.
    // A leaf's triangles are tested 8 at a time, so a triangle is cheap: on
    // CornellBox-Water 0.15 (leaves of about 8) traced 20% faster than 1.0
    // (leaves of about 2), and 0.05-0.15 measured the same.
    float traversal_cost = 1.0f;
    float triangle_cost = 0.15f;
    BuildMode build = BuildMode::sequential;
    // Smaller subtrees stay in their parent's chunk: handing a chunk to another
    // thread (std::async, which the build first used, started one) costs tens of microseconds,
    // about what binning 16K triangles takes (CornellBox-Water, 7,088 triangles, built 5x slower
    // with 1K chunks then).
    size_t min_chunk_triangles = 16384;
    int max_chunk_depth = 4;  // no new chunk starts deeper: 2 + 4 + 8 + 16 chunks at most
  };

  explicit BinnedSahBuilder(const Config& config) : config_(config) {}
  // Triangles with a non-finite corner are left out: the triangle test never
  // hits them (every comparison with NaN fails, and an infinite edge gives NaN);
  // so are exact copies of a lower id (distinct_triangles.h).
  // On build_executor(config.build).
  BinaryBvh build(const Scene& scene) const;
  // On `executor`, whatever config.build says: the same tree on any executor.
  BinaryBvh build(const Scene& scene, const Executor& executor) const;
  // The depth limit build() applies.
  int depth_limit() const;

 private:
  Config config_;
};

}  // namespace tracer
