#include "app/distributed/distributed_reference.h"

#include <chrono>

#include "app/distributed/distributed_render.h"
#include "tracer/base/error.h"

namespace tracelab {
namespace {

enum Tag : int { kPlan = 21 };
enum Plan : char { kCached = 'c', kRender = 'r' };

}  // namespace

DistributedReference distributed_reference(ProcessGroup& group, const std::string& scene_file,
                                           std::shared_ptr<const tracer::Scene> scene,
                                           const tracer::RenderSettings& view) {
  tracer::RenderSettings settings = reference_settings(view, *scene);
  settings.threads = view.threads;
  DistributedReference result;
  Reference& reference = result.reference;
  const std::chrono::milliseconds limit = silence_limit();
  if (group.rank() == 0) {
    reference.path = reference_path(scene_file, settings);
    std::optional<Reference> cached = read_cached_reference(reference.path, settings);
    const char plan = cached ? kCached : kRender;
    for (int r = 1; r < group.size(); ++r) group.send(r, kPlan, std::string_view(&plan, 1), limit);
    if (cached) {
      reference = std::move(*cached);
      return result;
    }
    announce_reference_render(settings, reference.path);
  } else {
    std::optional<Message> plan = group.receive(limit);
    if (!plan || plan->from != 0 || plan->tag != kPlan || plan->bytes.size() != 1)
      throw tracer::RenderError("rank 0 did not say within " +
                                std::to_string(limit.count() / 1000) +
                                " s whether the reference is cached");
    if (plan->bytes[0] == kCached) return result;
  }
  tracer::Renderer renderer(std::move(scene));
  const auto start = std::chrono::steady_clock::now();
  DistributedFrame frame = render_distributed(group, renderer, settings, true);
  if (group.rank() != 0) return result;
  reference.render_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  reference.image = std::move(frame.linear);
  result.place_ms = frame.place_ms;
  result.wait_ms = frame.wait_ms;
  cache_reference(reference);
  return result;
}

}  // namespace tracelab
