#pragma once
// The value of `view --overlay-depth A..B`: the depths of the BVH overlay's
// boxes, from A to B (the root is depth 0), or an InputError naming the flag.
#include <string>
#include <utility>

namespace tracelab {

inline constexpr int kMaxOverlayDepth = 64;  // deeper than any tree the builders make

std::pair<int, int> parse_depth_range(const std::string& text, const char* flag);

}  // namespace tracelab
