#pragma once
// Writing an output file so that no reader ever sees half of it and a
// failure loses nothing:
//   - a regular file (or a new one) is written to a temporary file created
//     exclusively in the same folder (never following a link planted there),
//     every write, the fsync and the close checked, then renamed over the
//     target, which keeps its mode;
//   - a symbolic link is followed and its target replaced so; the link stays;
//   - a character device (/dev/null, /dev/stdout) or a FIFO with a reader is
//     written in place; a directory, a block device, a socket or a FIFO with
//     no reader is refused.
// Any failure throws OutputError naming the path and the system's reason,
// with the temporary file removed and the old file as it was.
#include <string>
#include <string_view>

namespace tracer {

// `what` names the content in messages ("PNG", "stats JSON").
void write_file_atomically(const std::string& path, std::string_view bytes, const char* what);

// On SIGINT, SIGTERM, SIGHUP or SIGQUIT, removes the temporary files of the
// writes in flight, then dies of the signal as it would have. Called once by
// the program (a library should not take signals on its own).
void remove_partial_files_on_signal();

// Tests: the next write_file_atomically fails at this step, as if the disk
// were full (ENOSPC), once.
enum class WriteStep { none, create, write, sync, close, rename };
void fail_next_atomic_write_at(WriteStep step);

}  // namespace tracer
