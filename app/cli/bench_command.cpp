#include "app/cli/bench_command.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <thread>

#include "app/bench/accuracy_bench.h"
#include "app/bench/build_bench.h"
#include "app/bench/frame_breakdown_bench.h"
#include "app/bench/growth_bench.h"
#include "app/bench/ladder_bench.h"
#include "app/bench/load_bench.h"
#include "app/bench/ray_kinds_bench.h"
#include "app/bench/scheduler_bench.h"
#include "app/bench/stability_bench.h"
#include "app/cli/sweep_command.h"
#include "app/io/scene_files.h"
#include "app/io/stats_json.h"
#include "tracer/base/error.h"
#include "tracer/render/stage_table.h"

namespace tracelab {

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
  sub->add_option(
         "--tables", command.tables,
         "Tables to print: ladder, schedulers, build, rays (Mrays/s per kind of ray, "
         "each kind traced alone), frame (where the Whitted frame's time goes: each phase alone, "
         "per --stages, default wide and embree), growth (the scene alone and with a generated "
         "sphere "
         "of --growth-triangles inside its box, 1024x768 unless --width/--height say "
         "otherwise), load (reading the scene as OBJ, glTF and PLY)")
      ->delimiter(',')
      ->check(CLI::IsMember({"ladder", "schedulers", "build", "rays", "frame", "growth", "load"}))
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
  sub->add_option("--scheduler-accel,--scheduler-structure", command.scheduler_accel,
                  "The acceleration structure the schedulers table runs on")
      ->capture_default_str();
  sub->add_flag("--accuracy", command.accuracy,
                "Speed against accuracy: every configuration's ms and error against the "
                "view's reference (default size 128x96, k 3)");
  sub->add_flag("--stability", command.stability,
                "The named scenarios where methods fail, each with its rule (exit 1 if one fails)");
  sub->add_flag("--quick", command.quick, "With --stability: the smaller cases the tests use");
  sub->add_option("--sweep", command.sweep_path,
                  "Run a sweep file's jobs (one a line: SCENE [render flags] [--k N] [--error]), "
                  "shared out among the ranks under mpirun; a rerun skips finished jobs");
  sub->add_option("--out", command.sweep_out,
                  "With --sweep: the results folder, one file a job (default: SWEEP.results)");
  command.command = sub;
  return sub;
}

int run_bench_command(const BenchCommand& command) {
  if (!command.sweep_path.empty())
    return run_sweep_command({command.sweep_path, command.sweep_out, command.csv_path});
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
    LadderBenchOptions ladder;
    ladder.k = command.k;
    ladder.budget_seconds = command.budget_seconds;
    ladder.stages = stages;
    ladder.reference = tracer::find_stage(command.reference_stage);
    if (!ladder.reference)
      throw tracer::InputError("--reference: unknown stage '" + command.reference_stage +
                               "' (known: " + tracer::stage_names() + ")");
    if (!tracer::find_accel(ladder.reference->accel)->exact)
      throw tracer::InputError("--reference: " + command.reference_stage +
                               " is not bit-exact; pick an exact stage");
    all_match = run_ladder_table(scene, base, ladder, csv) && all_match;
  }
  if (has_table("schedulers")) {
    SchedulerBenchOptions schedulers;
    schedulers.k = command.k;
    schedulers.accel = command.scheduler_accel;
    all_match = run_scheduler_table(scene, base, schedulers, csv) && all_match;
  }
  if (has_table("build")) {
    BuildBenchOptions build;
    build.k = command.k;
    build.budget_seconds = command.budget_seconds;
    all_match = run_build_table(*scene, base, build, csv) && all_match;
  }
  if (has_table("rays")) {
    RayKindsBenchOptions rays;
    rays.k = command.k;
    rays.budget_seconds = command.budget_seconds;
    all_match = run_ray_kinds_table(scene, base, rays, csv) && all_match;
  }
  if (has_table("frame")) {
    FrameBreakdownOptions frame;
    frame.k = command.k;
    frame.budget_seconds = command.budget_seconds;
    if (!command.stages.empty()) frame.stages = stages;
    all_match = run_frame_breakdown_table(scene, base, frame, csv).answers_match && all_match;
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
  if (has_table("load")) {
    LoadBenchOptions load;
    if (command.command && command.command->count("--k") > 0) load.k = command.k;
    load.budget_seconds = command.budget_seconds;
    all_match = run_load_table(*scene, load, csv) && all_match;
  }
  if (!command.csv_path.empty()) write_text_file(command.csv_path, csv.str(), "bench CSV");
  if (!all_match) {
    std::fprintf(stderr, "bench: some stage did not reproduce the sequential image or tree\n");
    return 1;
  }
  return 0;
}

}  // namespace tracelab
