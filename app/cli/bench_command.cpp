#include "app/cli/bench_command.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "app/bench/accuracy_bench.h"
#include "app/bench/bench_clock.h"
#include "app/bench/growth_bench.h"
#include "app/bench/ray_kinds_bench.h"
#include "app/bench/same_tree.h"
#include "app/bench/stability_bench.h"
#include "app/io/scene_files.h"
#include "app/io/stats_json.h"
#include "tracer/base/error.h"
#include "tracer/image/image_error.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

struct Timing {
  int runs = 0;
  double best_ms = 0.0;
  double median_ms = 0.0;
};

Timing summarise(std::vector<double> samples) {
  std::sort(samples.begin(), samples.end());
  Timing t;
  t.runs = int(samples.size());
  t.best_ms = samples.front();
  t.median_ms = samples[samples.size() / 2];
  return t;
}

struct StageRow {
  const tracer::StagePreset* stage;
  int threads;
  Timing timing;
  tracer::FrameStats frame;
  long differing_pixels;
  bool exact = true;                 // the structure promises the sequential image
  tracer::ImageError image_error{};  // against the reference, for a structure that is not exact
};

}  // namespace

CLI::App* add_bench_command(CLI::App& app, BenchCommand& command) {
  CLI::App* sub = app.add_subcommand(
      "bench", "Time every stage (k-best) and the octree build, checking images first");
  // The report's frame: 1024x768. Sequential takes minutes there, so a
  // smaller default; the table prints the size it used.
  command.options.settings.width = 256;
  command.options.settings.height = 192;
  add_render_options(*sub, command.options, OptionSet::bench);
  sub->add_option("--k", command.k, "Timed runs per stage; the best is reported")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sub->add_option("--budget", command.budget_seconds,
                  "Seconds per stage after which no further runs start (at least one runs)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  sub->add_option("--stages", command.stages, "Stages to time (default: all)")->delimiter(',');
  sub->add_option("--tables", command.tables,
                  "Tables to print: ladder, schedulers, build, rays (Mrays/s per kind of ray, "
                  "each kind traced alone), growth (the scene alone and with a generated sphere "
                  "of --growth-triangles inside its box, 1024x768 unless --width/--height say "
                  "otherwise)")
      ->delimiter(',')
      ->check(CLI::IsMember({"ladder", "schedulers", "build", "rays", "growth"}))
      ->capture_default_str();
  sub->add_option("--growth-triangles", command.growth_triangles,
                  "The growth table's generated sphere: about this many triangles")
      ->check(CLI::Range(size_t(8), size_t(100000000)))
      ->capture_default_str();
  sub->add_option("--csv", command.csv_path, "Also write the rows as CSV");
  sub->add_option("--reference", command.reference_stage,
                  "The exact stage whose image every stage must equal (sequential takes 100 s "
                  "a frame at 1024x768; every exact stage gives its image)")
      ->capture_default_str();
  sub->add_option("--scheduler-structure", command.scheduler_structure,
                  "The structure the schedulers table runs on")
      ->capture_default_str();
  sub->add_flag("--accuracy", command.accuracy,
                "Speed against accuracy: every configuration's ms and error against the "
                "view's reference (default size 128x96, k 3)");
  sub->add_flag("--stability", command.stability,
                "The named scenarios where methods fail, each with its rule (exit 1 if one fails)");
  sub->add_flag("--quick", command.quick, "With --stability: the smaller cases the tests use");
  command.command = sub;
  return sub;
}

int run_bench_command(const BenchCommand& command) {
  if (command.stability) return run_stability_bench(command.csv_path, command.quick);
  if (command.accuracy) {
    RenderOptions options = command.options;
    const bool sized = command.command && (command.command->count("--width") > 0 ||
                                           command.command->count("--height") > 0);
    if (!sized) {  // the reference costs 256 spp x 16 light samples a pixel
      options.settings.width = 128;
      options.settings.height = 96;
    }
    AccuracyBenchOptions accuracy;
    accuracy.csv_path = command.csv_path;
    if (command.command && command.command->count("--k") > 0) accuracy.k = command.k;
    if (command.command && command.command->count("--budget") > 0)
      accuracy.budget_seconds = command.budget_seconds;
    return run_accuracy_bench(options.scene, resolve_settings(options), accuracy);
  }
  tracer::RenderSettings base = resolve_settings(command.options);
  std::vector<const tracer::StagePreset*> stages;
  if (command.stages.empty()) {
    for (const tracer::StagePreset& stage : tracer::stage_presets()) stages.push_back(&stage);
  } else {
    for (const std::string& name : command.stages) {
      const tracer::StagePreset* stage = tracer::find_stage(name);
      if (!stage)
        throw tracer::InputError("--stages: unknown stage '" + name +
                                 "' (known: " + tracer::stage_names() + ")");
      stages.push_back(stage);
    }
  }
  const auto has_table = [&](const char* name) {
    return std::find(command.tables.begin(), command.tables.end(), name) != command.tables.end();
  };
  const auto scene = load_scene(command.options.scene);
  const int threads = base.resolved_threads();
  std::ostringstream csv;
  csv << "table,stage,accel,scheduler,threads,width,height,runs,best_ms,median_ms,"
         "speedup,mrays_per_s,rays,differing_pixels,report_ms,report_speedup,bytes_per_triangle,"
         "ratio_to_embree\n";
  std::printf("# tracelab bench: %s (%zu triangles), %dx%d, %d thread%s, k = %d, %u cores\n\n",
              scene->source.c_str(), scene->triangle_count(), base.width, base.height, threads,
              threads == 1 ? "" : "s", command.k, std::thread::hardware_concurrency());

  bool all_match = true;
  if (has_table("ladder")) {
    // The reference image is the reference stage's (sequential unless
    // --reference names another exact stage). When that stage is timed too
    // it goes first and its warm-up run is the reference; otherwise it is
    // rendered once, untimed.
    const tracer::StagePreset* reference_stage = tracer::find_stage(command.reference_stage);
    if (!reference_stage)
      throw tracer::InputError("--reference: unknown stage '" + command.reference_stage +
                               "' (known: " + tracer::stage_names() + ")");
    if (!tracer::find_accel(reference_stage->accel)->exact)
      throw tracer::InputError("--reference: " + command.reference_stage +
                               " is not bit-exact; pick an exact stage");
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
    // Every stage keeps its renderer, and the timed runs go round-robin over
    // the stages: on a shared machine a burst of load then hits every stage
    // alike instead of one.
    struct Timed {
      tracer::RenderSettings settings;
      std::unique_ptr<tracer::Renderer> renderer;
      std::vector<double> samples;
      double spent_ms = 0.0;
    };
    std::vector<StageRow> rows;
    std::vector<Timed> timed;
    for (const tracer::StagePreset* stage : stages) {
      Timed t;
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
    for (int run = 0; run < command.k; ++run)
      for (size_t i = 0; i < timed.size(); ++i) {
        Timed& t = timed[i];
        if (run > 0 && t.spent_ms > command.budget_seconds * 1e3) continue;
        std::fprintf(stderr, "\rbench: round %d/%d, %-12s", run + 1, command.k,
                     rows[i].stage->name);
        std::fflush(stderr);
        tracer::Image image;
        const double start = now_ms();
        t.samples.push_back(t.renderer->render(t.settings, image).render_ms);
        t.spent_ms += now_ms() - start;
      }
    std::fprintf(stderr, "\n");
    for (size_t i = 0; i < rows.size(); ++i) rows[i].timing = summarise(timed[i].samples);
    const StageRow* sequential = nullptr;
    for (const StageRow& row : rows)
      if (std::string(row.stage->name) == "sequential") sequential = &row;
    const double report_sequential = tracer::find_stage("sequential")->report_ms;

    const StageRow* embree = nullptr;
    for (const StageRow& row : rows)
      if (std::string(row.stage->accel) == "embree") embree = &row;

    std::printf("## Table 3.1: stages (k-best of %d, %dx%d, timed round-robin)\n\n", command.k,
                base.width, base.height);
    std::printf(
        "| stage | structure + scheduler | threads | runs | best ms | median ms | "
        "speed-up | Mrays/s | bytes/triangle | vs embree | image vs %s | report ms | "
        "report speed-up |\n",
        reference_stage->name);
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|\n");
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
          "| %s | %s + %s | %d | %d | %.1f | %.1f | %s | %.2f | %.1f | %s | %s | %s | %s |\n",
          row.stage->name, row.stage->accel, row.stage->scheduler, row.threads, row.timing.runs,
          row.timing.best_ms, row.timing.median_ms, speedup_text, mrays, per_triangle, embree_text,
          check, report_ms_text, report_speedup_text);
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
  }

  if (has_table("schedulers")) {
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
        t.settings.accel = command.scheduler_structure;
        t.settings.scheduler = kind.name;
        t.settings.threads = count;
        t.label = kind.name;
        t.renderer = std::make_unique<tracer::Renderer>(scene);
        tracer::Image image;
        t.renderer->render(t.settings, image);  // warm-up and the check
        if (first_image.rgba.empty()) first_image = image;
        if (tracer::count_differing_pixels(image, first_image) != 0) {
          std::fprintf(stderr, "bench: %s + %s on %d threads changed the image\n",
                       command.scheduler_structure.c_str(), kind.name, count);
          all_match = false;
        }
        timed.push_back(std::move(t));
      }
    }
    for (int run = 0; run < command.k; ++run)
      for (Timed& t : timed) {
        std::fprintf(stderr, "\rbench: schedulers round %d/%d", run + 1, command.k);
        tracer::Image image;
        t.samples.push_back(t.renderer->render(t.settings, image).render_ms);
      }
    std::fprintf(stderr, "\n");
    std::printf("## Schedulers on %s (k-best of %d, %dx%d, timed round-robin)\n\n",
                command.scheduler_structure.c_str(), command.k, base.width, base.height);
    std::printf(
        "| scheduler | threads | best ms | median ms | scaling |\n|---|---:|---:|---:|---:|\n");
    for (const Timed& t : timed) {
      const Timing timing = summarise(t.samples);
      double one_thread_ms = 0.0;
      for (const Timed& u : timed)
        if (u.label == t.label && u.settings.threads == 1)
          one_thread_ms = summarise(u.samples).best_ms;
      std::printf("| %s | %d | %.1f | %.1f | %.2fx |\n", t.label.c_str(), t.settings.threads,
                  timing.best_ms, timing.median_ms, one_thread_ms / timing.best_ms);
      csv << "schedulers," << t.label << "," << command.scheduler_structure << "," << t.label << ","
          << t.settings.threads << "," << base.width << "," << base.height << "," << timing.runs
          << "," << timing.best_ms << "," << timing.median_ms << ",,,,,,,,\n";
    }
    std::printf("\n");
  }

  if (has_table("build")) {
    std::printf("## Table 3.2: builds (k-best of %d)\n\n", command.k);
    std::printf(
        "| structure | build | runs | best ms | median ms | depth limit | nodes | leaves | "
        "bytes/triangle | same tree as sequential |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
    for (const tracer::AccelKind& kind : tracer::accel_kinds()) {
      if (!kind.uses_tree_settings && kind.exact) continue;  // the brute-force lists build nothing
      tracer::RenderSettings settings = base;
      settings.build = tracer::BuildMode::sequential;
      const std::unique_ptr<tracer::Accel> sequential_tree = kind.build(*scene, settings);
      for (tracer::BuildMode mode : {tracer::BuildMode::sequential, tracer::BuildMode::parallel}) {
        if (!kind.uses_tree_settings && mode == tracer::BuildMode::parallel) continue;
        settings.build = mode;
        std::vector<double> samples;
        std::optional<bool> same;
        tracer::AccelStats stats;
        const double start = now_ms();
        for (int run = 0; run < command.k; ++run) {
          std::fprintf(stderr, "\rbench: %s %s build run %d/%d", kind.name,
                       tracer::build_mode_name(mode), run + 1, command.k);
          const double t0 = now_ms();
          const std::unique_ptr<tracer::Accel> tree = kind.build(*scene, settings);
          samples.push_back(now_ms() - t0);
          const std::optional<bool> equal = same_tree(*tree, *sequential_tree);
          if (equal) same = same.value_or(true) && *equal;
          stats = tree->stats();
          if (now_ms() - start > command.budget_seconds * 1e3) break;
        }
        std::fprintf(stderr, "\n");
        all_match = all_match && same.value_or(true);
        const Timing t = summarise(samples);
        const double per_triangle =
            double(stats.bytes) / double(std::max<size_t>(scene->triangle_count(), 1));
        std::printf("| %s | %s | %d | %.2f | %.2f | %d | %zu | %zu | %.1f | %s |\n", kind.name,
                    kind.uses_tree_settings ? tracer::build_mode_name(mode) : "its own", t.runs,
                    t.best_ms, t.median_ms, stats.depth_limit, stats.nodes, stats.leaves,
                    per_triangle,
                    !same   ? "-"
                    : *same ? "yes"
                            : "NO");
        csv << "build," << tracer::build_mode_name(mode) << "," << kind.name << ",,,,," << t.runs
            << "," << t.best_ms << "," << t.median_ms << ",,,,," << (same.value_or(true) ? 0 : 1)
            << ",,," << per_triangle << ",\n";
      }
    }
    std::printf("\nThe report: 22 ms sequential for its octree; its parallel build lost a box.\n");
    std::printf(
        "Parallel builds run std::async tasks (sah and wide: a subtree of at least 16K "
        "triangles each, and the binning of nodes of 128K or more in halves), whatever "
        "--threads says; this machine has %u cores.\n",
        std::thread::hardware_concurrency());
    std::printf(
        "Target (issue 5, 2-core AVX2 machine): SAH build at most 1.3 ms for CornellBox-Water "
        "and 200 ms for 1,000,000 triangles on 2 threads (Embree's own: 1.3 ms / 228 ms); "
        "--tables growth measures the million.\n\n");
  }
  if (has_table("rays")) {
    RayKindsBenchOptions rays;
    rays.k = command.k;
    rays.budget_seconds = command.budget_seconds;
    all_match = run_ray_kinds_table(scene, base, rays, csv) && all_match;
  }
  if (has_table("growth")) {
    tracer::RenderSettings settings = base;
    const bool sized = command.command && (command.command->count("--width") > 0 ||
                                           command.command->count("--height") > 0);
    if (!sized) {  // the frame
      settings.width = 1024;
      settings.height = 768;
    }
    GrowthBenchOptions growth;
    growth.k = command.k;
    growth.budget_seconds = command.budget_seconds;
    growth.sphere_triangles = command.growth_triangles;
    all_match = run_growth_table(scene, settings, growth, csv) && all_match;
  }
  if (!command.csv_path.empty()) write_text_file(command.csv_path, csv.str());
  if (!all_match) {
    std::fprintf(stderr, "bench: some stage did not reproduce the sequential image or tree\n");
    return 1;
  }
  return 0;
}

}  // namespace tracelab
