#pragma once
// What goes wrong on the display side: a shader that does not compile, a GL
// context too old. The viewer reports it and falls back to a PNG.
#include <stdexcept>

namespace tracelab::display {

class DisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tracelab::display
