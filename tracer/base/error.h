#pragma once
// The ways a request can fail without being a bug.
#include <stdexcept>
#include <string>

namespace tracer {

// Bad input from the user: a broken OBJ, an absurd flag. The message names the
// file and line or the flag; the CLI prints it and exits with status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output the system would not take: a full disk, a read-only folder, a
// directory where a file should go. The message names the path and the
// system's reason; whatever was on disk before is intact. Exit status 1.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A frame that could not be rendered (the system refused a thread, the user
// cancelled it). The image is incomplete and must not be used.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tracer
