#pragma once
// How a tree is built: on the calling thread, or on the process's shared
// parallel executor (the report's parallel build). Both must give the same tree.
#include <span>

#include "tracer/base/name_table.h"
#include "tracer/schedule/executor.h"

namespace tracer {

enum class BuildMode { sequential, parallel };

// --build, the panel's build row and the stats' "build".
inline std::span<const NamedValue<BuildMode>> build_modes() {
  static constexpr NamedValue<BuildMode> kRows[] = {
      {BuildMode::sequential, "sequential", "on the calling thread"},
      {BuildMode::parallel, "parallel",
       "on every core, the same tree: the report's parallel build"},
  };
  return kRows;
}

inline const char* build_mode_name(BuildMode mode) { return name_of(build_modes(), mode); }

// The executor a build in `mode` runs on: the one place a build mode becomes threads.
inline const Executor& build_executor(BuildMode mode) {
  static const SequentialExecutor sequential;
  if (mode == BuildMode::parallel) return shared_parallel_executor();
  return sequential;
}

}  // namespace tracer
