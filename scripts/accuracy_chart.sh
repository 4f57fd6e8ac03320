#!/usr/bin/env bash
# Speed against accuracy for one scene: installs matplotlib, builds, runs
# `tracelab bench --accuracy` (the reference is cached after the first run)
# and draws the chart.
#   bash scripts/accuracy_chart.sh [SCENE.obj] [bench flags...]
# Output: out/accuracy.csv, out/accuracy.md, out/accuracy.png and .svg.
# The committed chart is docs/figures/accuracy-water.{png,svg}, beside the
# dated figures file that says how it was made (docs/figures/README.md).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install_deps.sh" python3-matplotlib
"$root/scripts/build.sh" "$root/build"
mkdir -p "$root/out"
"$root/build/app/tracelab" bench --accuracy --csv "$root/out/accuracy.csv" "$@" | tee "$root/out/accuracy.md"
/usr/bin/python3 "$root/scripts/accuracy_chart.py" "$root/out/accuracy.csv" "$root/out/accuracy"
