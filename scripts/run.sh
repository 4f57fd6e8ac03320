#!/usr/bin/env bash
# The main job: install, build Release, render the bundled default scene to
# out/default.png and print its stats (out/default.json).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh" "$root/build"
mkdir -p "$root/out"
"$root/build/app/tracelab" render -o "$root/out/default.png" --stats "$root/out/default.json" "$@"
