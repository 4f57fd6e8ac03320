#!/usr/bin/env bash
# Prints one line per rendered image: scene, flags, SHA-256 of the PNG.
# Run it before and after a change that must not change any image (a
# refactor) and diff the two outputs:
#   scripts/image_digests.sh build/app/tracelab > before.txt
# Every stage, on the bundled scenes and (when present) CornellBox-Water,
# plus the knobs that reach other code paths (threads, BVH depth, leaf size,
# parallel builds, the watertight test, samples, area lights, offsets, packets).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exe="${1:-$root/build/app/tracelab}"
size=(--width "${DIGEST_WIDTH:-96}" --height "${DIGEST_HEIGHT:-72}")
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

# The stage names, from the error an unknown stage gets: "(known: a, b, c)".
stages=$( ("$exe" render --stage '?' 2>&1 || true) | sed -n 's/.*(known: \(.*\)).*/\1/p' | tr -d ',')
[ -n "$stages" ] || { echo "image_digests: no stage names from $exe" >&2; exit 1; }
pairs=("--accel octree --scheduler tiles" "--accel wide --scheduler tbb"
       "--accel sah --scheduler row-threads" "--accel flat --scheduler sequential")
scenes=("$root"/scenes/default.obj "$root"/scenes/tests/*.obj)
water="${TRACELAB_SHARED:-$root/../shared}/scenes/CornellBox-Water.obj"
[ -f "$water" ] && scenes+=("$water")

variants=(
  ""
  "--threads 1"
  "--threads 3"
  "--bvh-depth 2 --leaf-size 1"
  "--build parallel"
  "--intersector watertight"
  "--spp 4 --light-samples 2 --offset robust --seed 7"
  "--packets off --max-depth 2"
)

render() {  # scene, flags...
  local scene="$1"; shift
  if "$exe" render "$scene" "${size[@]}" "$@" -o "$out/image.png" >/dev/null 2>"$out/err"; then
    sha256sum "$out/image.png" | cut -c1-16
  else
    echo "error: $(head -c 200 "$out/err" | tr '\n' ' ' | sed "s|$root/||g")"
  fi
}

for scene in "${scenes[@]}"; do
  name="$(basename "$scene")"
  for stage in $stages; do
    for variant in "${variants[@]}"; do
      # shellcheck disable=SC2086
      echo "$name --stage $stage $variant: $(render "$scene" --stage "$stage" $variant)"
    done
  done
  for pair in "${pairs[@]}"; do
    # shellcheck disable=SC2086
    echo "$name $pair: $(render "$scene" $pair)"
  done
done
