#pragma once
// A sweep: a plain text file, one job a line, each line what `tracelab
// bench --sweep` runs as one job: a scene and render flags, with --k N
// (timed runs, default 3) and --error (measure against the view's
// reference) among them, e.g.
//   # scene                          flags
//   /work/shared/scenes/dragon.obj   --stage wide --threads 1 --k 5
// Blank lines and lines starting with '#' are skipped. A job is known by
// its text (whitespace runs count as one space): its id is a hash of it, so
// an edited line is a new job and an unchanged one keeps its result.
#include <string>
#include <vector>

namespace tracelab {

struct SweepJob {
  int line = 0;      // 1-based, in the sweep file
  std::string text;  // the line, trimmed, whitespace runs as one space
  std::string id;    // 16 hex digits of a hash of text
};

// Throws InputError naming the file (unreadable, not a regular file, too
// large, binary, or no job at all).
std::vector<SweepJob> read_sweep_file(const std::string& path);
// One job from one line's text (for tests and the lines above).
SweepJob sweep_job(int line, const std::string& text);

}  // namespace tracelab
