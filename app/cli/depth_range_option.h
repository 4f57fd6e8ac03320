#pragma once
// The value of `view --overlay-depth A..B`: the depths of the BVH overlay's
// boxes, from A to B (the root is depth 0, the deepest display::
// kMaxOverlayDepth), or an InputError naming the flag.
#include <string>
#include <utility>

namespace tracelab {

std::pair<int, int> parse_depth_range(const std::string& text, const char* flag);

}  // namespace tracelab
