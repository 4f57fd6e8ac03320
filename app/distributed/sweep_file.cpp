#include "app/distributed/sweep_file.h"

#include <cstdio>
#include <set>
#include <sstream>

#include "tracer/base/error.h"
#include "tracer/base/read_file.h"

namespace tracelab {
namespace {

constexpr size_t kMaxSweepFileBytes = size_t(16) << 20;

}  // namespace

SweepJob sweep_job(int line, const std::string& text) {
  SweepJob job;
  job.line = line;
  std::istringstream words(text);
  for (std::string word; words >> word;) job.text += (job.text.empty() ? "" : " ") + word;
  uint64_t hash = 0xcbf29ce484222325ull;  // FNV-1a: a name for the result file
  for (unsigned char c : job.text) hash = (hash ^ c) * 0x100000001b3ull;
  char id[17];
  std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(hash));
  job.id = id;
  return job;
}

std::vector<SweepJob> read_sweep_file(const std::string& path) {
  const std::string text = tracer::read_regular_file(path, "sweep", kMaxSweepFileBytes);
  if (text.find('\0') != std::string::npos)
    throw tracer::InputError(path + ": a binary file, not a sweep (one job a line)");
  std::vector<SweepJob> jobs;
  std::set<std::string> seen;
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    SweepJob job = sweep_job(number, line);
    if (!seen.insert(job.id).second) {
      std::fprintf(stderr, "tracelab: warning: %s:%d: the same job as an earlier line; run once\n",
                   path.c_str(), number);
      continue;
    }
    jobs.push_back(std::move(job));
  }
  if (jobs.empty()) throw tracer::InputError(path + ": no job (one job a line: SCENE [FLAGS])");
  return jobs;
}

}  // namespace tracelab
