#!/usr/bin/env bash
# The viewer's window shots in docs/images/, made by its scripted mode
# (view --frames N --window-shot F) under Xvfb, so anyone can make them
# again after a change to the viewer:
#   scripts/window_shots.sh [path/to/tracelab]
# A new shot is one more `shot NAME FLAGS...` line below.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exe="${1:-$root/build/app/tracelab}"
shared="${TRACELAB_SHARED:-$root/../shared}/scenes"
scene="$shared/CornellBox-Water.obj"
[ -f "$scene" ] || scene="$root/scenes/default.obj"
out="$root/docs/images"
mkdir -p "$out"
command -v xvfb-run >/dev/null || { echo "window_shots: needs xvfb-run (apt-get install xvfb)" >&2; exit 1; }

shot() {
  local name="$1"
  shift
  xvfb-run -a -s "-screen 0 1280x800x24" \
    "$exe" view "$scene" --window 1152x720 --frames 1 --threads 2 --window-shot "$out/$name.png" "$@"
}

# The pixel inspector on the glass sphere: the ray tree (reflection and
# refraction children) and, per structure, the boxes and triangles each ray
# tested; the primary ray's visited boxes on the image.
shot see-why-inspector --stage sah-tiles --inspect 510,470
# The SAH tree's top levels over the image, blue (root) to red (depth 4).
shot see-why-overlay --stage sah-tiles --overlay-depth 0..4
# First frames of scenes without emitters, on the automatic view: Sponza's
# atrium from inside, the dragon under the key light near the eye.
for mesh in sponza dragon; do
  if [ -f "$shared/$mesh.obj" ]; then scene="$shared/$mesh.obj" shot "first-frame-$mesh"; fi
done
ls -l "$out"/see-why-*.png "$out"/first-frame-*.png
