#include "app/bench/same_tree.h"

#include "tracer/accel/octree_bvh.h"
#include "tracer/accel/sah_bvh.h"
#include "tracer/accel/wide_bvh.h"

namespace tracelab {

std::optional<bool> same_tree(const tracer::Accel& a, const tracer::Accel& b) {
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
