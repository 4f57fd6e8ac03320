#include "app/distributed/job_handout.h"

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "app/distributed/wire_format.h"
#include "tracer/base/error.h"

namespace tracelab {
namespace {

using Clock = std::chrono::steady_clock;

enum Tag : int { kReady = 31, kJob = 32, kResult = 33, kStop = 34, kBeat = 35, kFinish = 36 };

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// One job on a thread of its own, so the thread that talks MPI stays free.
class JobThread {
 public:
  JobThread(const JobRunner& run, SweepJob job)
      : thread_([this, &run, job = std::move(job)] {
          SweepRow row = run(job);
          std::lock_guard lock(mutex_);
          row_ = std::move(row);
          changed_.notify_all();
        }) {}
  ~JobThread() { thread_.join(); }
  // The row, once the job ended within `wait`.
  std::optional<SweepRow> wait_for(std::chrono::milliseconds wait) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, wait, [&] { return row_.has_value(); });
    return row_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<SweepRow> row_;
  std::thread thread_;  // last: starts once the rest exists
};

std::string encode_job(const SweepJob& job) {
  WireWriter out;
  out.put(int32_t(job.line)).put_text(job.text).put_text(job.id);
  return out.bytes();
}

SweepJob decode_job(const std::string& bytes) {
  WireReader in(bytes);
  SweepJob job;
  job.line = in.get<int32_t>();
  job.text = in.get_text();
  job.id = in.get_text();
  return job;
}

// After kStop, a rank waits (rank 0 beating) for kFinish, whose byte says
// whether every rank is alive to meet in MPI_Finalize: after a lost rank,
// Open MPI's MPI_Finalize may wait for ever, so then nobody calls it.
bool wait_for_finish(ProcessGroup& group, std::chrono::milliseconds limit) {
  for (;;) {
    std::optional<Message> message = group.receive(limit);
    if (!message)
      throw tracer::RenderError("rank 0 sent nothing for " + std::to_string(limit.count() / 1000) +
                                " s (killed, or its host is gone)");
    if (message->tag == kFinish) return message->bytes == "1";
  }
}

// Ranks other than 0: ask, run, answer, until told to stop; then whether
// to meet in MPI_Finalize.
bool serve_jobs(ProcessGroup& group, const JobRunner& run) {
  const std::chrono::milliseconds limit = silence_limit();
  group.send(0, kReady, {}, limit);
  for (auto asked = Clock::now();; asked = Clock::now()) {
    std::optional<Message> message = group.receive(limit);
    if (!message)
      throw tracer::RenderError("rank 0 sent nothing for " + std::to_string(limit.count() / 1000) +
                                " s (killed, or its host is gone)");
    if (message->tag == kStop) return wait_for_finish(group, limit);
    if (message->tag != kJob) continue;
    const double handout_ms = ms_since(asked);
    const SweepJob job = decode_job(message->bytes);
    std::optional<SweepRow> row;
    {
      JobThread thread(run, job);
      for (auto beat = Clock::now(); !(row = thread.wait_for(std::chrono::milliseconds(50)));) {
        if (Clock::now() - beat >= kHeartbeatInterval) {
          group.send(0, kBeat, {}, limit);
          beat = Clock::now();
        }
      }
    }
    row->rank = group.rank();
    row->handout_ms = handout_ms;
    group.send(0, kResult, encode_row(*row), limit);
  }
}

struct RankState {
  enum { asking, busy, stopped, lost } state = asking;
  int job = -1;  // index into jobs while busy
  Clock::time_point last_heard;
};

}  // namespace

std::vector<SweepRow> hand_out_jobs(ProcessGroup& group, const std::vector<SweepJob>& jobs,
                                    const JobRunner& run,
                                    const std::function<void(const SweepRow&)>& on_result,
                                    HandoutCost& cost) {
  if (group.rank() != 0) {
    if (!serve_jobs(group, run)) cost.ranks_lost = 1;
    return {};
  }
  const std::chrono::milliseconds limit = silence_limit();
  std::vector<SweepRow> rows(jobs.size());
  for (size_t i = 0; i < jobs.size(); ++i) {
    rows[i].job_id = jobs[i].id;
    rows[i].line = jobs[i].line;
    rows[i].job = jobs[i].text;
    rows[i].status = JobStatus::not_done;
    rows[i].error = "not run";
  }
  std::deque<int> pending;
  for (int i = 0; i < int(jobs.size()); ++i) pending.push_back(i);
  std::vector<RankState> ranks(size_t(group.size()));
  for (RankState& r : ranks) r.last_heard = Clock::now();
  ranks[0].state = RankState::stopped;  // rank 0's own jobs run on `local`
  const auto record = [&](int index, SweepRow row) {
    row.job_id = jobs[size_t(index)].id;
    row.line = jobs[size_t(index)].line;
    row.job = jobs[size_t(index)].text;
    on_result(row);
    rows[size_t(index)] = std::move(row);
  };
  // Gives rank r its next job, or tells it to stop.
  const auto answer = [&](int r) {
    RankState& rank = ranks[size_t(r)];
    const auto start = Clock::now();
    try {
      if (pending.empty()) {
        group.send(r, kStop, {}, limit);
        rank.state = RankState::stopped;
      } else {
        const int index = pending.front();
        group.send(r, kJob, encode_job(jobs[size_t(index)]), limit);
        pending.pop_front();
        rank.state = RankState::busy;
        rank.job = index;
        ++cost.jobs_handed_out;
        std::fprintf(stderr, "tracelab: sweep: line %d -> rank %d\n", jobs[size_t(index)].line, r);
      }
    } catch (const tracer::RenderError& e) {
      std::fprintf(stderr, "tracelab: warning: rank %d: %s; it gets no more jobs\n", r, e.what());
      rank.state = RankState::lost;
      ++cost.ranks_lost;
    }
    cost.rank0_ms += ms_since(start);
  };
  std::unique_ptr<JobThread> local;
  int local_job = -1;
  const auto remote_active = [&] {
    for (const RankState& r : ranks)
      if (r.state == RankState::asking || r.state == RankState::busy) return true;
    return false;
  };
  auto last_beat = Clock::now();
  while (local || !pending.empty() || remote_active()) {
    if (Clock::now() - last_beat >= kHeartbeatInterval) {  // the stopped ranks wait for kFinish
      last_beat = Clock::now();
      for (int r = 1; r < group.size(); ++r)
        if (ranks[size_t(r)].state == RankState::stopped) try {
            group.send(r, kBeat, {}, limit);
          } catch (const tracer::RenderError&) {
            ranks[size_t(r)].state = RankState::lost;
            ++cost.ranks_lost;
          }
    }
    if (!local && !pending.empty()) {
      local_job = pending.front();
      pending.pop_front();
      std::fprintf(stderr, "tracelab: sweep: line %d -> rank 0\n", jobs[size_t(local_job)].line);
      local = std::make_unique<JobThread>(run, jobs[size_t(local_job)]);
    }
    const bool others = group.size() > 1 && remote_active();
    if (local) {
      if (std::optional<SweepRow> row =
              local->wait_for(std::chrono::milliseconds(others ? 0 : 50))) {
        local.reset();
        row->rank = 0;
        record(local_job, std::move(*row));
      }
    }
    if (!others) continue;
    std::optional<Message> message = group.receive(std::chrono::milliseconds(10));
    if (message && message->from > 0 && message->from < group.size()) {
      const auto start = Clock::now();
      const int r = message->from;
      RankState& rank = ranks[size_t(r)];
      rank.last_heard = Clock::now();
      if (message->tag == kResult && rank.state == RankState::busy) {
        std::optional<SweepRow> row = decode_row(message->bytes);
        if (!row) {
          row = SweepRow{};
          row->status = JobStatus::failed;
          row->error = "rank " + std::to_string(r) + " sent an unreadable result";
        }
        row->rank = r;
        cost.waited_ms += row->handout_ms;
        const int index = rank.job;
        rank.job = -1;
        cost.rank0_ms += ms_since(start);
        answer(r);  // first: writing the row (an fsync) would keep the rank waiting
        record(index, std::move(*row));
      } else if (message->tag == kReady && rank.state == RankState::asking) {
        cost.rank0_ms += ms_since(start);
        answer(r);
      }
    }
    for (int r = 1; r < group.size(); ++r) {
      RankState& rank = ranks[size_t(r)];
      if ((rank.state == RankState::asking || rank.state == RankState::busy) &&
          Clock::now() - rank.last_heard > limit) {
        const std::string why = "rank " + std::to_string(r) + " went silent for " +
                                std::to_string(limit.count() / 1000) +
                                " s while running it (killed?)";
        std::fprintf(stderr, "tracelab: warning: rank %d sent nothing for %lld s; %s\n", r,
                     static_cast<long long>(limit.count() / 1000),
                     rank.job >= 0 ? "its job is not done" : "it gets no jobs");
        if (rank.job >= 0) rows[size_t(rank.job)].error = why;
        rank.state = RankState::lost;
        rank.job = -1;
        ++cost.ranks_lost;
      }
    }
  }
  const std::string finalize = cost.ranks_lost == 0 ? "1" : "0";
  for (int r = 1; r < group.size(); ++r)
    if (ranks[size_t(r)].state == RankState::stopped) try {
        group.send(r, kFinish, finalize, limit);
      } catch (const tracer::RenderError&) {
        ++cost.ranks_lost;
      }
  return rows;
}

}  // namespace tracelab
