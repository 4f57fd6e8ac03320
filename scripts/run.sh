#!/usr/bin/env bash
# The main job: install, build Release, open the viewer on the bundled
# default scene. With no display it says so and renders the scene to
# out/default.png instead.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh" "$root/build"
mkdir -p "$root/out"
exec "$root/build/app/tracelab" view -o "$root/out/default.png" "$@"
