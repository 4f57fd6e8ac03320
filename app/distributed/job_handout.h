#pragma once
// A sweep's jobs shared out among the group's ranks: rank 0 hands them out
// one at a time to whichever rank asks (a rank asks when it starts and with
// each result), and runs jobs itself on a thread of its own meanwhile, so
// one process does the whole sweep and N processes share it with no static
// split. Jobs differ in cost by orders of magnitude (a 64-spp reference
// against a 1-spp frame), so a split fixed in advance would leave ranks idle.
// A busy rank beats every kHeartbeatInterval; one silent for silence_limit()
// is counted as dead and the job it held as not done (a rerun does it).
#include <functional>
#include <vector>

#include "app/distributed/process_group.h"
#include "app/distributed/sweep_file.h"
#include "app/distributed/sweep_results.h"

namespace tracelab {

// Runs one job; never throws (a failure is a failed row).
using JobRunner = std::function<SweepRow(const SweepJob&)>;

struct HandoutCost {
  double rank0_ms = 0.0;   // rank 0's time answering requests: receiving, sending jobs
  double waited_ms = 0.0;  // the other ranks' time from asking for a job to getting it, summed
  int jobs_handed_out = 0;
  // Ranks that went silent (rank 0), or 1 when rank 0 said some did (the
  // others): then no rank calls ProcessGroup::finish, since Open MPI's
  // MPI_Finalize may wait for ever for a lost rank.
  int ranks_lost = 0;
};

// Every rank calls it; `jobs` matters on rank 0 only. Rank 0 calls
// on_result for each job as it ends (done or failed, on this thread) and
// returns every job's row in jobs' order (not done: held by a rank that
// went silent). The other ranks return nothing once rank 0 says stop;
// throws RenderError when rank 0 goes silent.
std::vector<SweepRow> hand_out_jobs(ProcessGroup& group, const std::vector<SweepJob>& jobs,
                                    const JobRunner& run,
                                    const std::function<void(const SweepRow&)>& on_result,
                                    HandoutCost& cost);

}  // namespace tracelab
