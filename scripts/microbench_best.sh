#!/usr/bin/env bash
# The best (lowest) time of each microbenchmark over interleaved repetitions:
# on a shared machine the minimum is the run least disturbed by other work.
#   scripts/microbench_best.sh FILTER [REPETITIONS]   (default 10)
# e.g. scripts/microbench_best.sh 'BM_PrimaryRays/(wide|embree)/.*/CornellBox'
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
filter="${1:?usage: scripts/microbench_best.sh FILTER [REPETITIONS]}"
repetitions="${2:-10}"
binary="$root/build/bench/tracelab_microbench"
[ -x "$binary" ] || "$root/scripts/build.sh" "$root/build" -DTRACELAB_BENCH=ON
"$binary" --benchmark_filter="$filter" --benchmark_repetitions="$repetitions" \
  --benchmark_enable_random_interleaving=true --benchmark_min_time=0.3 \
  --benchmark_format=json 2>/dev/null |
  python3 -c '
import json, sys
best = {}
for run in json.load(sys.stdin)["benchmarks"]:
    if run.get("run_type") != "iteration":
        continue
    name = run["run_name"]
    best[name] = min(best.get(name, float("inf")), run["real_time"])
    unit = run["time_unit"]
for name in sorted(best):
    print(f"{name}\t{best[name]:.2f} {unit}")
'
