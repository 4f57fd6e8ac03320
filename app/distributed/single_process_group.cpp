// The build without MPI: every command runs in this process alone.
#include "app/distributed/process_group.h"

namespace tracelab {

std::unique_ptr<ProcessGroup> join_single_process();

bool built_with_mpi() { return false; }
std::unique_ptr<ProcessGroup> join_process_group() { return join_single_process(); }

}  // namespace tracelab
