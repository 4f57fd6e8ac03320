#include "app/distributed/process_group.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>

#include "tracer/base/error.h"

namespace tracelab {
namespace {

class SingleProcess final : public ProcessGroup {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::string implementation() const override { return "one process"; }
  void send(int to, int, std::string_view, std::chrono::milliseconds) override {
    throw tracer::RenderError("no rank " + std::to_string(to) + " in a one-process run");
  }
  std::optional<Message> receive(std::chrono::milliseconds wait) override {
    std::this_thread::sleep_for(wait);  // nobody else can send
    return std::nullopt;
  }
  void finish() override {}
};

}  // namespace

std::unique_ptr<ProcessGroup> join_single_process() { return std::make_unique<SingleProcess>(); }

std::chrono::milliseconds silence_limit() {
  const char* text = std::getenv("TRACELAB_MPI_TIMEOUT");
  if (!text || !*text) return std::chrono::milliseconds(10000);
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  if (*end != '\0' || !(seconds >= 0.5 && seconds <= 86400.0))
    throw tracer::InputError("TRACELAB_MPI_TIMEOUT: '" + std::string(text) +
                             "' is not a number of seconds from 0.5 to 86400");
  return std::chrono::milliseconds(std::llround(seconds * 1e3));
}

}  // namespace tracelab
