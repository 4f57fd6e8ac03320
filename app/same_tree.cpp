#include "app/same_tree.h"

#include "tracer/octree_bvh.h"
#include "tracer/sah_bvh.h"
#include "tracer/wide_bvh.h"

namespace tracelab {

std::optional<bool> same_tree(const tracer::Accelerator& a, const tracer::Accelerator& b) {
  if (const auto* octree = dynamic_cast<const tracer::OctreeBvh*>(&a))
    return octree->same_tree(dynamic_cast<const tracer::OctreeBvh&>(b));
  if (const auto* sah = dynamic_cast<const tracer::SahBvh*>(&a))
    return sah->same_tree(dynamic_cast<const tracer::SahBvh&>(b));
  using Wide = tracer::WideBvh<tracer::kWideBvhWidth>;
  if (const auto* wide = dynamic_cast<const Wide*>(&a))
    return wide->same_tree(dynamic_cast<const Wide&>(b));
  return std::nullopt;
}

}  // namespace tracelab
