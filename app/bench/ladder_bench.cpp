#include "app/bench/ladder_bench.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "app/bench/timed_frames.h"
#include "app/io/k_best.h"
#include "tracer/image/image_error.h"
#include "tracer/render/renderer.h"

namespace tracelab {
namespace {

struct StageRow {
  const tracer::StagePreset* stage;
  int threads;
  KBest timing;
  tracer::FrameStats frame;
  long differing_pixels;
  bool exact = true;                 // the structure promises the sequential image
  tracer::ImageError image_error{};  // against the reference, for a structure that is not exact
  double cpu_best_ms = 0.0;          // the render threads' CPU time, best of the timed runs
};

}  // namespace

bool run_ladder_table(std::shared_ptr<const tracer::Scene> scene,
                      const tracer::RenderSettings& base, const LadderBenchOptions& options,
                      std::ostream& csv) {
  bool all_match = true;
  // The reference image is the reference stage's (sequential unless
  // --reference names another exact stage). When that stage is timed too
  // it goes first and its warm-up run is the reference; otherwise it is
  // rendered once, untimed.
  const tracer::StagePreset* reference_stage = options.reference;
  std::vector<const tracer::StagePreset*> stages = options.stages;
  const auto is_reference = [&](const tracer::StagePreset* stage) {
    return stage == reference_stage;
  };
  std::stable_partition(stages.begin(), stages.end(), is_reference);
  tracer::Image reference;
  if (stages.empty() || !is_reference(stages.front())) {
    tracer::RenderSettings s = base;
    s.accel = reference_stage->accel;
    s.scheduler = reference_stage->scheduler;
    std::fprintf(stderr, "bench: reference image (%s)...\n", reference_stage->name);
    tracer::Renderer renderer(scene);
    renderer.render(s, reference);
  }
  std::vector<StageRow> rows;
  std::vector<TimedFrame> timed;
  for (const tracer::StagePreset* stage : stages) {
    TimedFrame t;
    t.label = stage->name;
    t.settings = base;
    t.settings.accel = stage->accel;
    t.settings.scheduler = stage->scheduler;
    t.renderer = std::make_unique<tracer::Renderer>(scene);
    tracer::Image image;
    StageRow row{stage, 0, {}, {}, 0};
    // Warm-up run, and the check before any time is reported.
    std::fprintf(stderr, "bench: %-12s warm-up and image check\n", stage->name);
    row.frame = t.renderer->render(t.settings, image);
    if (is_reference(stage)) reference = image;
    row.threads = row.frame.threads;
    row.differing_pixels = tracer::count_differing_pixels(image, reference);
    row.exact = tracer::find_accel(stage->accel)->exact;
    if (row.exact) all_match = all_match && row.differing_pixels == 0;
    if (!row.exact)
      row.image_error =
          tracer::measure_error(tracer::to_display(image), tracer::to_display(reference));
    rows.push_back(row);
    timed.push_back(std::move(t));
  }
  time_round_robin(timed, options.k, options.budget_seconds);
  for (size_t i = 0; i < rows.size(); ++i) {
    rows[i].timing = k_best(timed[i].render_ms);
    rows[i].cpu_best_ms = k_best(timed[i].cpu_ms).best_ms;
  }
  const StageRow* sequential = nullptr;
  for (const StageRow& row : rows)
    if (std::string(row.stage->name) == "sequential") sequential = &row;
  const double report_sequential = tracer::find_stage("sequential")->report_ms;

  const StageRow* embree = nullptr;
  for (const StageRow& row : rows)
    if (std::string(row.stage->accel) == "embree") embree = &row;

  std::printf("## Table 3.1: stages (k-best of %d, %dx%d, timed round-robin)\n\n", options.k,
              base.width, base.height);
  std::printf(
      "| stage | accel + scheduler | threads | runs | best ms | median ms | CPU ms | "
      "speed-up | Mrays/s | bytes/triangle | vs embree | image vs %s | report ms | "
      "report speed-up |\n",
      reference_stage->name);
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|\n");
  const double triangles = double(std::max<size_t>(scene->triangle_count(), 1));
  for (const StageRow& row : rows) {
    const double speedup = sequential ? sequential->timing.best_ms / row.timing.best_ms : 0.0;
    const double mrays = double(row.frame.rays.total()) / (row.timing.best_ms * 1e3);
    const double per_triangle = double(row.frame.accel.bytes) / triangles;
    const double to_embree = embree ? row.timing.best_ms / embree->timing.best_ms : 0.0;
    char check[96] = "identical";
    if (!row.exact) {
      std::snprintf(check, sizeof check, "%ld pixels differ (not exact), PSNR %.1f dB",
                    row.image_error.differing_pixels, row.image_error.psnr_db);
    } else if (row.differing_pixels != 0) {
      std::snprintf(check, sizeof check, "%ld pixels DIFFER", row.differing_pixels);
    }
    char speedup_text[32] = "-", embree_text[32] = "-";
    if (sequential) std::snprintf(speedup_text, sizeof speedup_text, "%.2fx", speedup);
    if (embree) std::snprintf(embree_text, sizeof embree_text, "%.2f", to_embree);
    // Stages beyond the report have no report figures.
    const bool in_report = row.stage->report_ms > 0.0;
    const double report_speedup = in_report ? report_sequential / row.stage->report_ms : 0.0;
    char report_ms_text[32] = "-", report_speedup_text[32] = "-";
    if (in_report) {
      std::snprintf(report_ms_text, sizeof report_ms_text, "%.0f", row.stage->report_ms);
      std::snprintf(report_speedup_text, sizeof report_speedup_text, "%.2fx", report_speedup);
    }
    std::printf(
        "| %s | %s + %s | %d | %d | %.1f | %.1f | %.1f | %s | %.2f | %.1f | %s | %s | %s | %s |\n",
        row.stage->name, row.stage->accel, row.stage->scheduler, row.threads, row.timing.runs,
        row.timing.best_ms, row.timing.median_ms, row.cpu_best_ms, speedup_text, mrays,
        per_triangle, embree_text, check, report_ms_text, report_speedup_text);
    csv << "stages," << row.stage->name << "," << row.stage->accel << "," << row.stage->scheduler
        << "," << row.threads << "," << base.width << "," << base.height << "," << row.timing.runs
        << "," << row.timing.best_ms << "," << row.timing.median_ms << ","
        << (sequential ? speedup : 0.0) << "," << mrays << "," << row.frame.rays.total() << ","
        << row.differing_pixels << "," << row.stage->report_ms << "," << report_speedup << ","
        << per_triangle << "," << to_embree << "\n";
  }
  if (!rows.empty()) {
    const tracer::RayCounts& r = rows.front().frame.rays;
    std::printf("\nRays per frame: %llu primary, %llu shadow, %llu secondary.\n",
                static_cast<unsigned long long>(r.primary),
                static_cast<unsigned long long>(r.shadow),
                static_cast<unsigned long long>(r.secondary));
  }
  std::printf("\n");
  return all_match;
}

}  // namespace tracelab
