#pragma once
// The processes one command runs in: the ranks of an MPI job (mpirun, srun),
// or this process alone (a build without MPI, or a run without a launcher).
// The commands see only this interface, so the build without MPI compiles
// the same command code. Messages are a tag and bytes, and nothing here
// blocks without a limit: a rank that died shows as silence (the callers'
// heartbeat timeouts) or as an error, never as a hang.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace tracelab {

struct Message {
  int from = 0;
  int tag = 0;
  std::string bytes;
};

class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  virtual int rank() const = 0;  // 0: the one that reduces, hands out work and writes
  virtual int size() const = 0;
  virtual std::string implementation() const = 0;  // "Open MPI v4.1.4, ..." or "one process"
  // Sends bytes to rank `to`; returns once they are on their way. Throws
  // tracer::RenderError when `to` takes nothing within `timeout` or MPI
  // reports an error.
  virtual void send(int to, int tag, std::string_view bytes, std::chrono::milliseconds timeout) = 0;
  // The next message from any rank, waiting at most `wait`; none if none came.
  virtual std::optional<Message> receive(std::chrono::milliseconds wait) = 0;
  // At the end: MPI_Finalize, which waits for every rank that is alive (rank
  // 0, last, for at most silence_limit(): then it exits with status 1). After
  // a failure the program exits without it, and the launcher ends the job.
  virtual void finish() = 0;
};

// True when this build distributes over MPI (CMake's TRACELAB_MPI, MPI found).
bool built_with_mpi();
// Joins the job's ranks when a launcher (mpirun, srun) started this process
// in a build with MPI, else a group of this process alone.
std::unique_ptr<ProcessGroup> join_process_group();

// How long a rank may stay silent (no message, no heartbeat) before rank 0
// counts it as dead: $TRACELAB_MPI_TIMEOUT seconds, default 10.
std::chrono::milliseconds silence_limit();
// How often a busy rank says it is alive.
inline constexpr std::chrono::milliseconds kHeartbeatInterval{1000};

}  // namespace tracelab
