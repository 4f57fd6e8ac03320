#!/usr/bin/env bash
# The test command: install, build Release with tests, run them all with ctest.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh" "$root/build" -DTRACELAB_TESTS=ON
cd "$root/build"
ctest --output-on-failure -j "$(nproc)"
