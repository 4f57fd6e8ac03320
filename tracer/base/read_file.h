#pragma once
// Reading a file the user named, as hostile input: only a regular file (not
// a directory, FIFO or device: /dev/zero never ends, a FIFO may never
// answer), at most a size fixed before a byte is read, and every failure one
// InputError naming the path and the system's reason.
#include <cstddef>
#include <string>

namespace tracer {

// Size limits of what tracelab reads, checked before reading.
inline constexpr size_t kMaxSceneFileBytes = size_t(2) << 30;      // OBJ: the largest meshes
inline constexpr size_t kMaxMaterialFileBytes = size_t(64) << 20;  // MTL
inline constexpr size_t kMaxImageFileBytes = size_t(1) << 30;      // PNG, PFM

// The whole file. `what` names it in messages ("scene", "material library").
// Throws InputError: "PATH: no such file", "PATH: is a directory, not a
// regular file", "PATH: is N bytes; a WHAT may be at most M", ...
std::string read_regular_file(const std::string& path, const char* what, size_t max_bytes);

// Whether path names a regular file (following symbolic links); false for
// anything else, and for a path the system cannot resolve.
bool is_regular_file(const std::string& path);

// The system's reason for errno `error`, in words ("Permission denied").
std::string system_reason(int error);

}  // namespace tracer
