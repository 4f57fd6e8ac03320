#!/usr/bin/env bash
# The README's window shots of the viewer's A/B comparison (docs/images/):
# the default scene's frame (1 sample per pixel, point lights) against its
# view's reference, split at the divider and as the false-colour difference.
# `render --reference` renders the reference once (about 3 minutes on 2
# cores) and caches it, so the viewer reads it at full quality instead of
# refining its own for minutes. The frame is 445x400, shown twice its size in
# the 1280x800 window's 890x800 image area.
#   scripts/window_shots_compare.sh [TRACELAB] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exe="${1:-$root/build/app/tracelab}"
out="${2:-$root/docs/images}"
mkdir -p "$out"
view=(--width 445 --height 400 --threads 2)
if [ -n "${DISPLAY:-}" ]; then
  on_display() { "$@"; }
else
  on_display() { xvfb-run -a -s "-screen 0 1280x800x24" "$@"; }
fi
"$exe" render "${view[@]}" --reference -o "$out/compare-reference.png"
on_display "$exe" view "${view[@]}" --frames 1 --compare split --screenshot "$out/compare-frame.png" \
  --window-shot "$out/compare-split.png"
on_display "$exe" view "${view[@]}" --frames 1 --compare diff --window-shot "$out/compare-difference.png"
# The same difference from the command line, for the numbers.
"$exe" compare "$out/compare-frame.png" "$out/compare-reference.png"
rm "$out/compare-frame.png" "$out/compare-reference.png"
