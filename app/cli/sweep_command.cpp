#include "app/cli/sweep_command.h"

#include <chrono>
#include <cstdio>

#include "app/cli/render_options.h"
#include "app/distributed/job_handout.h"
#include "app/distributed/process_group.h"
#include "app/io/k_best.h"
#include "app/io/reference_images.h"
#include "app/io/scene_files.h"
#include "app/io/stats_json.h"
#include "tracer/base/error.h"
#include "tracer/image/image_error.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void measure_job(const SweepJob& job, SweepRow& row) {
  CLI::App app("a sweep job");
  RenderOptions options;
  options.settings.width = 256;  // the bench's default size
  options.settings.height = 192;
  add_render_options(app, options, OptionSet::render);
  int k = 3;
  bool measure_error = false;
  app.add_option("--k", k)->check(CLI::Range(1, 1000));
  app.add_flag("--error", measure_error);
  try {
    app.parse(job.text, false);
  } catch (const CLI::ParseError& e) {
    throw tracer::InputError(e.what());
  }
  const tracer::RenderSettings settings = resolve_settings(options);
  const std::string scene_file = options.scene.empty() ? default_scene_path() : options.scene;
  const auto scene = load_scene(scene_file);
  tracer::Renderer renderer(scene);
  renderer.prepare(settings);
  tracer::Image image;
  const tracer::FrameStats warm_up = renderer.render(settings, image);
  std::vector<double> wall;
  for (int run = 0; run < k; ++run) wall.push_back(renderer.render(settings, image).render_ms);
  const KBest best = k_best(wall);
  row.scene = scene->source;
  row.stage = tracer::stage_label(settings);
  row.width = settings.width;
  row.height = settings.height;
  row.threads = warm_up.threads;
  row.spp = settings.spp;
  row.light_samples = settings.light_samples;
  row.bounces = settings.bounces;
  row.runs = best.runs;
  row.best_ms = best.best_ms;
  row.median_ms = best.median_ms;
  row.mrays_per_second = double(warm_up.rays.total()) / (best.best_ms * 1e3);
  if (measure_error) {
    const Reference reference = load_or_render_reference(scene_file, scene, settings);
    const tracer::ImageError error =
        tracer::measure_error(tracer::to_display(image), tracer::to_display(reference.image));
    row.measured_error = true;
    row.rmse = error.rmse;
    row.psnr_db = error.psnr_db;
  }
}

}  // namespace

SweepRow run_sweep_job(const SweepJob& job) {
  SweepRow row;
  row.job_id = job.id;
  row.line = job.line;
  row.job = job.text;
  const auto start = Clock::now();
  try {
    measure_job(job, row);
    row.status = JobStatus::done;
  } catch (const std::bad_alloc&) {
    row.status = JobStatus::failed;
    row.error = "out of memory";
  } catch (const std::exception& e) {
    row.status = JobStatus::failed;
    row.error = e.what();
  }
  row.job_seconds = seconds_since(start);
  return row;
}

int run_sweep_command(const SweepOptions& options) {
  // Every rank checks the file, so a bad one fails everywhere alike, before MPI starts.
  const std::vector<SweepJob> jobs = read_sweep_file(options.sweep_path);
  const std::string folder =
      options.results_folder.empty() ? options.sweep_path + ".results" : options.results_folder;
  const std::unique_ptr<ProcessGroup> group = join_process_group();
  HandoutCost cost;
  if (group->rank() != 0) {
    hand_out_jobs(*group, {}, run_sweep_job, nullptr, cost);
    if (cost.ranks_lost == 0) group->finish();
    return 0;
  }
  prepare_results_folder(folder);
  std::vector<SweepRow> rows(jobs.size());
  std::vector<SweepJob> to_run;
  std::vector<size_t> to_run_index;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (std::optional<SweepRow> done = read_done_row(folder, jobs[i])) {
      done->line = jobs[i].line;
      rows[i] = *done;
    } else {
      to_run.push_back(jobs[i]);
      to_run_index.push_back(i);
    }
  }
  std::fprintf(stderr,
               "tracelab: sweep %s: %zu jobs, %zu done before, %zu to run on %d process%s\n",
               options.sweep_path.c_str(), jobs.size(), jobs.size() - to_run.size(), to_run.size(),
               group->size(), group->size() == 1 ? "" : "es");
  const auto start = Clock::now();
  const auto on_result = [&](const SweepRow& row) {
    std::fprintf(stderr, "tracelab: sweep: line %d %s on rank %d in %.1f s%s%s\n", row.line,
                 job_status_name(row.status), row.rank, row.job_seconds,
                 row.error.empty() ? "" : ": ", row.error.c_str());
    try {
      write_row(folder, row);
    } catch (const tracer::OutputError& e) {
      std::fprintf(stderr, "tracelab: warning: %s; a rerun does the job again\n", e.what());
    }
  };
  const std::vector<SweepRow> ran = hand_out_jobs(*group, to_run, run_sweep_job, on_result, cost);
  for (size_t i = 0; i < ran.size(); ++i) rows[to_run_index[i]] = ran[i];
  const double sweep_seconds = seconds_since(start);

  int done = 0, failed = 0, not_done = 0;
  for (const SweepRow& row : rows)
    (row.status == JobStatus::done ? done : row.status == JobStatus::failed ? failed : not_done)++;
  std::printf("# tracelab bench --sweep %s: %zu jobs on %d process%s (%s), %.1f s\n\n",
              options.sweep_path.c_str(), jobs.size(), group->size(),
              group->size() == 1 ? "" : "es", group->implementation().c_str(), sweep_seconds);
  std::printf("%s\n", markdown_table(rows).c_str());
  std::printf("%d done (%zu before this run), %d failed, %d not done", done,
              jobs.size() - to_run.size(), failed, not_done);
  if (failed + not_done > 0) std::printf(" (a rerun retries them)");
  std::printf(".\n");
  if (group->size() > 1)
    std::printf(
        "Hand-out: %d jobs to other ranks; rank 0 spent %.1f ms answering, the ranks "
        "waited %.1f ms in all for their next job; %d rank%s lost.\n",
        cost.jobs_handed_out, cost.rank0_ms, cost.waited_ms, cost.ranks_lost,
        cost.ranks_lost == 1 ? "" : "s");
  const std::string csv = csv_table(rows);
  write_text_file(folder + "/sweep.csv", csv, "sweep CSV");
  std::printf("wrote      %s/sweep.csv\n", folder.c_str());
  if (!options.csv_path.empty()) {
    write_text_file(options.csv_path, csv, "sweep CSV");
    std::printf("wrote      %s\n", options.csv_path.c_str());
  }
  // After a lost rank nobody meets in MPI_Finalize (job_handout.h).
  if (cost.ranks_lost == 0) group->finish();
  return failed + not_done > 0 ? 1 : 0;
}

}  // namespace tracelab
