#pragma once
// The value of `inspect --pixel X,Y` and `view --inspect X,Y`: two decimal
// integers and nothing else, or an InputError naming the flag. The range is
// the image's, checked by tracer::validate_pixel once the size is known.
#include <string>
#include <utility>

namespace tracelab {

std::pair<int, int> parse_pixel(const std::string& text, const char* flag);

}  // namespace tracelab
