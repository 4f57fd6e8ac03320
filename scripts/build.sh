#!/usr/bin/env bash
# Configures and builds one flavour of tracelab.
#   scripts/build.sh [BUILD_DIR] [extra cmake args...]   (default: build, Release)
# BUILD_TARGETS="a b" builds only those targets (default: all).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
dir="${1:-$root/build}"
shift || true
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
targets=()
for t in ${BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$dir" -j "$(nproc)" "${targets[@]}"
