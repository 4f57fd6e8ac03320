#pragma once
// A sweep's results: one file a job in the results folder (<id>.row, as
// tab-separated key and value lines), written atomically the moment the job
// ends, so that a sweep stopped at any point keeps every finished job and a
// rerun skips them. A failed job's file holds its error; a rerun tries it
// again (the cause may be fixed). The table lists every job of the sweep
// file in its order: its row, its error, or "not done".
#include <optional>
#include <string>
#include <vector>

#include "app/distributed/sweep_file.h"

namespace tracelab {

enum class JobStatus { done, failed, not_done };
const char* job_status_name(JobStatus status);  // "done", "failed", "not done"

struct SweepRow {
  std::string job_id;
  int line = 0;
  std::string job;  // the job's text
  JobStatus status = JobStatus::not_done;
  std::string error;         // failed or not done: why
  int rank = 0;              // the rank that ran it
  double job_seconds = 0.0;  // the job's wall time: load, build, warm-up, runs, error
  double handout_ms = 0.0;   // from the rank's asking for a job to its arrival (rank 0: 0)
  // A done job's measurement.
  std::string scene;
  std::string stage;  // a preset's name, or accel+scheduler
  int width = 0, height = 0, threads = 0, spp = 0, light_samples = 0, bounces = 0;
  int runs = 0;
  double best_ms = 0.0, median_ms = 0.0, mrays_per_second = 0.0;
  bool measured_error = false;  // --error: rmse and psnr_db below
  double rmse = 0.0, psnr_db = 0.0;
};

std::string encode_row(const SweepRow& row);
// None for text that is not a whole row (a corrupt or foreign file).
std::optional<SweepRow> decode_row(const std::string& text);

// The results folder, created if missing; throws InputError when the path
// is not a folder, OutputError when it cannot be created.
void prepare_results_folder(const std::string& folder);
std::string row_path(const std::string& folder, const SweepJob& job);
// Atomic; throws OutputError naming the file.
void write_row(const std::string& folder, const SweepRow& row);
// The finished (done) row of this job in the folder, if any.
std::optional<SweepRow> read_done_row(const std::string& folder, const SweepJob& job);

std::string markdown_table(const std::vector<SweepRow>& rows);
std::string csv_table(const std::vector<SweepRow>& rows);

}  // namespace tracelab
