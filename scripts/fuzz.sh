#!/usr/bin/env bash
# Builds the libFuzzer harnesses in tests/fuzz/ with clang (ASan + UBSan) and
# runs each for a bounded time on its corpus (tests/fuzz/corpus/<name>/), as
# many at once as there are cores:
#   scripts/fuzz.sh [SECONDS_EACH]        (default 60)
# A crash leaves its input in build-fuzz/artifacts-<name>/, printed in base64
# with the sanitizer's report, and exits non-zero; turn it into a
# named regression test (tests/obj_loader_test.cpp, tests/image_error_test.cpp,
# tests/exr_image_test.cpp, tests/gltf_loader_test.cpp, tests/ply_loader_test.cpp)
# and add the input to the corpus.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
out="$root/build-fuzz"
mkdir -p "$out"
cxx="${FUZZ_CXX:-clang++}"
# -march as CMake's TRACELAB_ARCH default: the tracer's SIMD headers need AVX2
# and FMA (tracer/geometry/avx2.h), and the camera is built from them.
flags=(-std=c++20 -O1 -g -march=x86-64-v3 -fsanitize=fuzzer,address,undefined
       -fno-sanitize-recover=all -I"$root")
common=("$root"/tracer/base/read_file.cpp "$root"/tracer/base/atomic_file.cpp
        "$root"/tracer/base/file_extension.cpp)

# shellcheck disable=SC2207  # pkg-config's words are meant to split
exr=($(pkg-config --cflags --libs OpenEXR))
jobs_at_once="$(nproc)"
# Runs "$@" in the background, at most $jobs_at_once at a time.
in_pool() {
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_at_once" ]; do wait -n || true; done
  "$@" &
}
build() {  # name, sources...
  local name="$1"; shift
  if ! "$cxx" "${flags[@]}" "$@" "${common[@]}" -ltinyobjloader -lstb -ltinygltf -lassimp \
      "${exr[@]}" -o "$out/$name" >"$out/$name.build.log" 2>&1; then
    cat "$out/$name.build.log"; touch "$out/$name.failed"
  fi
}
rm -f "$out"/*.failed
echo "fuzz: building the harnesses, $jobs_at_once at a time"
in_pool build obj_loader_fuzzer "$root"/tests/fuzz/obj_loader_fuzzer.cpp \
  "$root"/tracer/scene/obj_loader.cpp "$root"/tracer/scene/polygon_triangulation.cpp \
  "$root"/tracer/scene/scene.cpp
scene=("$root"/tracer/scene/polygon_triangulation.cpp "$root"/tracer/scene/scene.cpp)
in_pool build gltf_loader_fuzzer "$root"/tests/fuzz/gltf_loader_fuzzer.cpp \
  "$root"/tracer/scene/gltf_loader.cpp "${scene[@]}" "$root"/tracer/geometry/camera.cpp
in_pool build ply_loader_fuzzer "$root"/tests/fuzz/ply_loader_fuzzer.cpp \
  "$root"/tracer/scene/ply_loader.cpp "$root"/tracer/scene/ply_structure.cpp "${scene[@]}"
in_pool build image_reader_fuzzer "$root"/tests/fuzz/image_reader_fuzzer.cpp \
  "$root"/tracer/image/image.cpp "$root"/tracer/image/float_image.cpp
in_pool build exr_reader_fuzzer "$root"/tests/fuzz/exr_reader_fuzzer.cpp "$root"/tracer/image/exr_image.cpp
wait
if ls "$out"/*.failed >/dev/null 2>&1; then echo "fuzz: a harness did not build"; exit 1; fi

names=(obj_loader_fuzzer image_reader_fuzzer exr_reader_fuzzer gltf_loader_fuzzer ply_loader_fuzzer)
# One harness: its log in $out/<name>.log, and $out/<name>.failed if it found something.
fuzz() {
  local name="$1"
  local corpus="$root/tests/fuzz/corpus/${name%_fuzzer}"
  local work="$out/corpus-${name%_fuzzer}"
  local artifacts="$out/artifacts-${name%_fuzzer}"
  mkdir -p "$work" "$artifacts"
  rm -f "$artifacts"/*
  # Debian's stb asks malloc for 2 GB of address space (never touched: the
  # RSS stays under 400 MB) on some corrupt zlib streams before it fails, e.g.
  # tests/fuzz/known/stb_png_2gb_malloc.bin (a harness input: its first byte 0 picks PNG); the RSS limit still bounds it.
  local malloc_limit=2048
  [ "$name" = image_reader_fuzzer ] && malloc_limit=4096
  # -rss_limit_mb: an input that makes the reader allocate gigabytes is a bug.
  # Assimp leaks on its PLY parse errors (tests/assimp_lsan.supp says why).
  if ! (cd "$out" && LSAN_OPTIONS="suppressions=$root/tests/assimp_lsan.supp" \
        "./$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -malloc_limit_mb="$malloc_limit" -max_len=65536 -print_final_stats=1 \
        -artifact_prefix="$artifacts/" "$work" "$corpus" >"$out/${name%_fuzzer}.log" 2>&1); then
    touch "$out/$name.failed"
  fi
}
echo "fuzz: ${#names[@]} harnesses for $seconds s each, $jobs_at_once at a time"
for name in "${names[@]}"; do in_pool fuzz "$name"; done
wait

status=0
for name in "${names[@]}"; do
  log="$out/${name%_fuzzer}.log"
  echo "fuzz: $name for $seconds s (corpus tests/fuzz/corpus/${name%_fuzzer})"
  if [ ! -f "$out/$name.failed" ]; then
    tail -n 8 "$log"
    continue
  fi
  status=1
  # The report (its first 60 lines: the stack that says where) and the input.
  grep -n -m1 -A60 -E "ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer)|runtime error:" \
    "$log" || tail -n 60 "$log"
  tail -n 4 "$log"
  for input in "$out/artifacts-${name%_fuzzer}"/*; do
    if [ -f "$input" ]; then echo "fuzz: $input, base64:"; head -c 4096 "$input" | base64; fi
  done
done
exit $status
