#pragma once
// k-best timing, as the report times its stages: of k runs, the best (the
// run least disturbed by the rest of the machine) and the median.
#include <algorithm>
#include <vector>

namespace tracelab {

struct KBest {
  int runs = 0;
  double best_ms = 0.0;
  double median_ms = 0.0;
};

inline KBest k_best(std::vector<double> samples_ms) {
  KBest t;
  if (samples_ms.empty()) return t;
  std::sort(samples_ms.begin(), samples_ms.end());
  t.runs = int(samples_ms.size());
  t.best_ms = samples_ms.front();
  t.median_ms = samples_ms[samples_ms.size() / 2];
  return t;
}

}  // namespace tracelab
