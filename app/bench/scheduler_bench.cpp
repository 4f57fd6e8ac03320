#include "app/bench/scheduler_bench.h"

#include <cstdio>
#include <vector>

#include "app/bench/timed_frames.h"
#include "app/io/k_best.h"
#include "tracer/image/image_error.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab {

bool run_scheduler_table(std::shared_ptr<const tracer::Scene> scene,
                         const tracer::RenderSettings& base, const SchedulerBenchOptions& options,
                         std::ostream& csv) {
  bool all_match = true;
  const int threads = base.resolved_threads();
  // The pooled schedulers side by side on one structure, at 1 and at the
  // bench's thread count, timed round-robin like the ladder.
  std::vector<TimedFrame> timed;
  tracer::Image first_image;
  for (const tracer::SchedulerKind& kind : tracer::scheduler_kinds()) {
    if (!kind.uses_threads) continue;
    std::vector<int> thread_counts{1};
    if (threads > 1) thread_counts.push_back(threads);
    for (int count : thread_counts) {
      TimedFrame t;
      t.settings = base;
      t.settings.accel = options.accel;
      t.settings.scheduler = kind.name;
      t.settings.threads = count;
      t.label = std::string(kind.name) + ", " + std::to_string(count) + " threads";
      t.renderer = std::make_unique<tracer::Renderer>(scene);
      tracer::Image image;
      t.renderer->render(t.settings, image);  // warm-up and the check
      if (first_image.rgba.empty()) first_image = image;
      if (tracer::count_differing_pixels(image, first_image) != 0) {
        std::fprintf(stderr, "bench: %s + %s on %d threads changed the image\n",
                     options.accel.c_str(), kind.name, count);
        all_match = false;
      }
      timed.push_back(std::move(t));
    }
  }
  time_round_robin(timed, options.k);
  std::printf("## Schedulers on %s (k-best of %d, %dx%d, timed round-robin)\n\n",
              options.accel.c_str(), options.k, base.width, base.height);
  std::printf(
      "| scheduler | threads | best ms | median ms | CPU ms | scaling |\n"
      "|---|---:|---:|---:|---:|---:|\n");
  for (const TimedFrame& t : timed) {
    const KBest timing = k_best(t.render_ms);
    const std::string& scheduler = t.settings.scheduler;
    double one_thread_ms = 0.0;
    for (const TimedFrame& u : timed)
      if (u.settings.scheduler == scheduler && u.settings.threads == 1)
        one_thread_ms = k_best(u.render_ms).best_ms;
    std::printf("| %s | %d | %.1f | %.1f | %.1f | %.2fx |\n", scheduler.c_str(), t.settings.threads,
                timing.best_ms, timing.median_ms, k_best(t.cpu_ms).best_ms,
                one_thread_ms / timing.best_ms);
    csv << "schedulers," << scheduler << "," << options.accel << "," << scheduler << ","
        << t.settings.threads << "," << base.width << "," << base.height << "," << timing.runs
        << "," << timing.best_ms << "," << timing.median_ms << ",,,,,,,,\n";
  }
  std::printf("\n");
  return all_match;
}

}  // namespace tracelab
