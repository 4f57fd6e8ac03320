#include "app/cli/depth_range_option.h"

#include <charconv>

#include "app/display/box_overlay.h"
#include "tracer/base/error.h"

namespace tracelab {

std::pair<int, int> parse_depth_range(const std::string& text, const char* flag) {
  const std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
  const auto bad = [&](const std::string& why) {
    return tracer::InputError(std::string(flag) + " '" + shown + "': " + why);
  };
  const std::string form = "expected A..B, two depths from 0 (the root) to " +
                           std::to_string(display::kMaxOverlayDepth) + " with A <= B (e.g. " +
                           flag + " 0..3)";
  const size_t dots = text.find("..");
  if (dots == std::string::npos) throw bad(form);
  const std::string parts[2] = {text.substr(0, dots), text.substr(dots + 2)};
  int values[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const char* first = parts[i].data();
    const char* last = first + parts[i].size();
    const auto [end, error] = std::from_chars(first, last, values[i]);
    if (parts[i].empty() || error != std::errc() || end != last) throw bad(form);
    if (values[i] < 0 || values[i] > display::kMaxOverlayDepth) throw bad(form);
  }
  if (values[0] > values[1]) throw bad("the first depth is deeper than the second; " + form);
  return {values[0], values[1]};
}

}  // namespace tracelab
