#pragma once
// `tracelab bench --sweep SWEEP`: every job of a sweep file (app/distributed/
// sweep_file.h) timed as the bench times a stage (a warm-up frame, then k
// runs, best and median) and, with --error, measured against its view's
// reference; shared out among the ranks under mpirun (job_handout.h), each
// row written to the results folder as its job ends, finished jobs skipped
// on a rerun, and every job's row or error printed at the end as Markdown
// (stdout) and CSV (RESULTS/sweep.csv, and --csv when given).
#include <string>

#include "app/distributed/sweep_results.h"

namespace tracelab {

struct SweepOptions {
  std::string sweep_path;
  std::string results_folder;  // empty: SWEEP.results beside the sweep file
  std::string csv_path;        // empty: only RESULTS/sweep.csv
};

// One job: its line parsed as `tracelab render`'s flags (default size
// 256x192, as the bench) plus --k N (default 3) and --error. Never throws:
// a bad flag or a missing scene is a failed row with its message.
SweepRow run_sweep_job(const SweepJob& job);

// Exit status 0 when every job is done, 1 when one failed or was not done.
int run_sweep_command(const SweepOptions& options);

}  // namespace tracelab
