#pragma once
// load_or_render_reference (app/io/reference_images.h) across a group: rank
// 0 reads the cache, and when it holds no usable reference every rank
// renders its rows of it (distributed_render.h) and rank 0 caches it. Rank 0
// alone decides and tells the others, so ranks that see the cache
// differently (another host, a write in between) cannot disagree.
#include <memory>
#include <string>

#include "app/distributed/process_group.h"
#include "app/io/reference_images.h"

namespace tracelab {

struct DistributedReference {
  Reference reference;    // rank 0: the reference; other ranks: empty
  double place_ms = 0.0;  // as in DistributedFrame, when rendered now
  double wait_ms = 0.0;
};

// Every rank calls it alike. The reference renders with view.threads
// threads per rank (0: all cores): the image is the same either way.
DistributedReference distributed_reference(ProcessGroup& group, const std::string& scene_file,
                                           std::shared_ptr<const tracer::Scene> scene,
                                           const tracer::RenderSettings& view);

}  // namespace tracelab
