// The build without MPI: every command runs in this process alone.
#include <cstdio>
#include <cstdlib>

#include "app/distributed/process_group.h"

namespace tracelab {

std::unique_ptr<ProcessGroup> join_single_process();

bool built_with_mpi() { return false; }

std::unique_ptr<ProcessGroup> join_process_group() {
  // Under mpirun each copy would do the whole command: say so once.
  const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (rank && size && std::atoi(size) > 1 && std::atoi(rank) == 0)
    std::fprintf(stderr,
                 "tracelab: warning: built without MPI (TRACELAB_MPI): each of the %s processes "
                 "mpirun started runs the whole command alone\n",
                 size);
  return join_single_process();
}

}  // namespace tracelab
