#pragma once
// How a tree is built: on the calling thread, or with std::async tasks (the
// report's parallel build). Both must give the same tree.
namespace tracer {

enum class BuildMode { sequential, parallel };

inline const char* build_mode_name(BuildMode mode) {
  return mode == BuildMode::parallel ? "parallel" : "sequential";
}

}  // namespace tracer
