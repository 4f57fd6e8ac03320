// The build with MPI: the ranks of the job that mpirun or srun started.
// Only the thread that joined calls MPI (MPI_THREAD_FUNNELED); errors come
// back as return codes (MPI_ERRORS_RETURN), never as an abort.
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "app/distributed/process_group.h"
#include "tracer/base/error.h"

namespace tracelab {

std::unique_ptr<ProcessGroup> join_single_process();

namespace {

std::string mpi_error_text(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  return std::string(text, size_t(length));
}

void check(int code, const std::string& what) {
  if (code != MPI_SUCCESS) throw tracer::RenderError(what + ": " + mpi_error_text(code));
}

// A launcher that starts MPI ranks sets one of these; without one, MPI_Init
// would start a singleton (slow, and useless for one process).
bool started_by_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (const char* value = std::getenv(name); value && *value) return true;
  return false;
}

class MpiProcesses final : public ProcessGroup {
 public:
  MpiProcesses() {
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::string implementation() const override {
    char text[MPI_MAX_LIBRARY_VERSION_STRING];
    int length = 0;
    MPI_Get_library_version(text, &length);
    std::string version(text, size_t(length));
    return version.substr(0, version.find_first_of(",\n"));
  }
  void send(int to, int tag, std::string_view bytes, std::chrono::milliseconds timeout) override {
    const std::string where = "sending to rank " + std::to_string(to);
    MPI_Request request;
    check(MPI_Isend(bytes.data(), int(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD, &request),
          where);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      int done = 0;
      check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), where);
      if (done) return;
      if (std::chrono::steady_clock::now() > deadline) {
        MPI_Cancel(&request);
        throw tracer::RenderError(where + ": it took nothing for " +
                                  std::to_string(timeout.count() / 1000) +
                                  " s (is it still running?)");
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  std::optional<Message> receive(std::chrono::milliseconds wait) override {
    const auto deadline = std::chrono::steady_clock::now() + wait;
    for (;;) {
      int arrived = 0;
      MPI_Status status;
      check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status),
            "MPI_Iprobe");
      if (arrived) {
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        Message message;
        message.from = status.MPI_SOURCE;
        message.tag = status.MPI_TAG;
        message.bytes.resize(size_t(count));
        check(MPI_Recv(message.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
                       MPI_COMM_WORLD, MPI_STATUS_IGNORE),
              "receiving from rank " + std::to_string(status.MPI_SOURCE));
        return message;
      }
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  void finish() override {
    if (finished_) return;
    finished_ = true;
    if (rank_ == 0 && size_ > 1) {
      // Rank 0 finishes last, when every other rank is in MPI_Finalize or
      // dead; one it counted as lost but still alive (stopped, frozen) would
      // keep MPI_Finalize waiting for ever, so it gets a time limit.
      std::thread([limit = silence_limit()] {
        std::this_thread::sleep_for(limit);
        std::fprintf(stderr,
                     "tracelab: warning: MPI_Finalize waited %lld s for a rank that went "
                     "silent; exiting without it\n",
                     static_cast<long long>(limit.count() / 1000));
        std::_Exit(1);
      }).detach();
    }
    MPI_Finalize();
  }

 private:
  int rank_ = 0;
  int size_ = 1;
  bool finished_ = false;
};

}  // namespace

bool built_with_mpi() { return true; }

std::unique_ptr<ProcessGroup> join_process_group() {
  if (!started_by_launcher()) return join_single_process();
  return std::make_unique<MpiProcesses>();
}

}  // namespace tracelab
