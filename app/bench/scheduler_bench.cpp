#include "app/bench/scheduler_bench.h"

#include <cstdio>
#include <vector>

#include "app/bench/k_best.h"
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
  struct Timed {
    std::string label;
    tracer::RenderSettings settings;
    std::unique_ptr<tracer::Renderer> renderer;
    std::vector<double> samples;
  };
  std::vector<Timed> timed;
  tracer::Image first_image;
  for (const tracer::SchedulerKind& kind : tracer::scheduler_kinds()) {
    if (!kind.uses_threads) continue;
    std::vector<int> thread_counts{1};
    if (threads > 1) thread_counts.push_back(threads);
    for (int count : thread_counts) {
      Timed t;
      t.settings = base;
      t.settings.accel = options.accel;
      t.settings.scheduler = kind.name;
      t.settings.threads = count;
      t.label = kind.name;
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
  for (int run = 0; run < options.k; ++run)
    for (Timed& t : timed) {
      std::fprintf(stderr, "\rbench: schedulers round %d/%d", run + 1, options.k);
      tracer::Image image;
      t.samples.push_back(t.renderer->render(t.settings, image).render_ms);
    }
  std::fprintf(stderr, "\n");
  std::printf("## Schedulers on %s (k-best of %d, %dx%d, timed round-robin)\n\n",
              options.accel.c_str(), options.k, base.width, base.height);
  std::printf(
      "| scheduler | threads | best ms | median ms | scaling |\n|---|---:|---:|---:|---:|\n");
  for (const Timed& t : timed) {
    const KBest timing = k_best(t.samples);
    double one_thread_ms = 0.0;
    for (const Timed& u : timed)
      if (u.label == t.label && u.settings.threads == 1) one_thread_ms = k_best(u.samples).best_ms;
    std::printf("| %s | %d | %.1f | %.1f | %.2fx |\n", t.label.c_str(), t.settings.threads,
                timing.best_ms, timing.median_ms, one_thread_ms / timing.best_ms);
    csv << "schedulers," << t.label << "," << options.accel << "," << t.label << ","
        << t.settings.threads << "," << base.width << "," << base.height << "," << timing.runs
        << "," << timing.best_ms << "," << timing.median_ms << ",,,,,,,,\n";
  }
  std::printf("\n");
  return all_match;
}

}  // namespace tracelab
