#pragma once
// A number as the scene loaders' messages print it: the stream's default
// six significant digits ("1e+30", "0.5"), enough to find the value in the
// file. A float prints as the double it widens to, as a stream does.
#include <sstream>
#include <string>

namespace tracer {

inline std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace tracer
