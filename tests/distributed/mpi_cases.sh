#!/usr/bin/env bash
# tracelab across MPI ranks, on the real program under mpirun (ctest's
# Distributed.* tests; tests/CMakeLists.txt):
#   mpi_cases.sh CASE TRACELAB SCENES_DIR
# CASE: render_parity, reference_parity, sweep_rerun, sweep_killed_rank,
# render_killed_rank. Exit 77 (ctest: skipped) when tracelab was built
# without MPI or mpirun is missing. Small images, a few samples: CI time.
set -euo pipefail
case_name="$1"
exe="$2"
scenes="$3"

if ! command -v mpirun >/dev/null || [ "$(ldd "$exe" | grep -c libmpi)" -eq 0 ]; then
  echo "skipped: $exe is built without MPI, or no mpirun"
  exit 77
fi
# Open MPI refuses root without these; the sandbox has no CMA (vader's
# single-copy mechanism) either.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none
export OMPI_MCA_rmaps_base_oversubscribe=1  # 3 ranks on a 2-core machine
# Under ASan (CI's sanitizer build) Open MPI's own allocations that live to
# exit would fail every case as leaks; memory errors are still caught.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export TRACELAB_CACHE_DIR="$work/cache"
scene="$scenes/default.obj"

fail() { echo "FAIL: $*"; exit 1; }
run_np() {  # run_np N ARGS...: tracelab under mpirun -np N
  local n="$1"; shift
  timeout 120 mpirun -np "$n" "$exe" "$@"
}

# The pid of rank $1 among the processes whose command line holds $2.
rank_pid() {
  local rank="$1" marker="$2" pid
  for pid in $(pgrep -f -- "$marker"); do
    [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = tracelab ] || continue
    if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$rank"; then
      echo "$pid"; return 0
    fi
  done
  return 1
}

case "$case_name" in
render_parity)
  # One process without mpirun, then 1, 2 and 3 ranks: the same PNG, PFM and EXR bytes.
  variants=("--width 64 --height 48"
            "--width 64 --height 45 --stage wide --spp 2"
            "--width 64 --height 48 --spp 3 --light-samples 2 --bounces 3")
  for v in "${variants[@]}"; do
    # shellcheck disable=SC2086
    "$exe" render "$scene" $v -o "$work/one.png" >/dev/null
    # shellcheck disable=SC2086
    "$exe" render "$scene" $v -o "$work/one.pfm" >/dev/null
    # shellcheck disable=SC2086
    "$exe" render "$scene" $v -o "$work/one.exr" >/dev/null
    for n in 1 2 3; do
      # shellcheck disable=SC2086
      run_np "$n" render "$scene" $v -o "$work/np$n.png" > "$work/out.txt"
      # shellcheck disable=SC2086
      run_np "$n" render "$scene" $v -o "$work/np$n.pfm" >/dev/null
      # shellcheck disable=SC2086
      run_np "$n" render "$scene" $v -o "$work/np$n.exr" >/dev/null
      cmp "$work/one.png" "$work/np$n.png" || fail "$v: PNG of -np $n differs from one process"
      cmp "$work/one.pfm" "$work/np$n.pfm" || fail "$v: PFM of -np $n differs from one process"
      cmp "$work/one.exr" "$work/np$n.exr" || fail "$v: EXR of -np $n differs from one process"
      if [ "$n" -gt 1 ]; then
        grep -q "^processes  $n " "$work/out.txt" || fail "-np $n: no processes line"
      fi
    done
    echo "ok: $v: -np 1, 2, 3 equal one process (PNG, PFM and EXR)"
  done
  ;;
reference_parity)
  # The reference's EXR cache file and its PNG, one process against 3 ranks.
  flags=(--width 32 --height 24 --light-samples 1)
  TRACELAB_CACHE_DIR="$work/one" "$exe" render "$scene" "${flags[@]}" --reference \
    -o "$work/one.png" >/dev/null
  TRACELAB_CACHE_DIR="$work/three" run_np 3 render "$scene" "${flags[@]}" --reference \
    -o "$work/three.png" > "$work/out.txt"
  one=$(find "$work/one" -name '*.exr'); three=$(find "$work/three" -name '*.exr')
  [ -n "$one" ] && [ -n "$three" ] || fail "no cached reference"
  [ "$(basename "$one")" = "$(basename "$three")" ] || fail "different cache keys"
  cmp "$one" "$three" || fail "the reference EXR of -np 3 differs from one process"
  cmp "$work/one.png" "$work/three.png" || fail "the reference PNG of -np 3 differs"
  # Cached now: all ranks agree to read it, and the PNG is the same again.
  TRACELAB_CACHE_DIR="$work/three" run_np 3 render "$scene" "${flags[@]}" --reference \
    -o "$work/again.png" > "$work/out.txt"
  grep -q "reference  cached" "$work/out.txt" || fail "the second run did not read the cache"
  cmp "$work/one.png" "$work/again.png" || fail "the cached reference PNG differs"
  echo "ok: reference of -np 3 equals one process (EXR cache file and PNG)"
  ;;
sweep_rerun)
  cat > "$work/jobs.sweep" <<JOBS
# scene  flags
$scene --width 32 --height 24 --k 2
$work/no-such-scene.obj --width 32 --height 24
$scene --width 32 --height 24 --spp 2 --error
$scene --width 32 --height 24 --no-such-flag
$scene --width 32 --height 24 --stage wide --k 1
JOBS
  set +e
  run_np 3 bench --sweep "$work/jobs.sweep" --out "$work/results" > "$work/first.txt" 2> "$work/first.err"
  status=$?
  set -e
  [ "$status" -eq 1 ] || { cat "$work/first.txt" "$work/first.err"; fail "exit $status, not 1 (two jobs fail)"; }
  [ "$(grep -c '| done |' "$work/first.txt")" -eq 3 ] || { cat "$work/first.txt"; fail "not 3 done rows"; }
  grep -q '| failed |.*no-such-scene.obj' "$work/first.txt" || fail "no failed row for the missing scene"
  grep -q '| failed |.*no-such-flag' "$work/first.txt" || fail "no failed row for the bad flag"
  [ "$(find "$work/results" -name '*.row' | wc -l)" -eq 5 ] || fail "not one row file a job"
  [ -s "$work/results/sweep.csv" ] || fail "no sweep.csv"
  [ "$(wc -l < "$work/results/sweep.csv")" -eq 6 ] || fail "sweep.csv: not a header and 5 rows"
  done_rows() { grep -l $'^status\tdone' "$work"/results/*.row | sort | xargs sha256sum; }
  done_before=$(done_rows)
  set +e
  run_np 3 bench --sweep "$work/jobs.sweep" --out "$work/results" > "$work/second.txt" 2> "$work/second.err"
  set -e
  grep -q "3 done before, 2 to run" "$work/second.err" || { cat "$work/second.err"; fail "the rerun did not skip the 3 done jobs"; }
  [ "$(grep -c '| done |' "$work/second.txt")" -eq 3 ] || fail "the rerun's table lost a done row"
  # The done rows are as the first run wrote them (only the failed ones ran again).
  [ "$(done_rows)" = "$done_before" ] || fail "the rerun rewrote a done job's row"
  [ "$(grep -c '^| [0-9]' "$work/second.txt")" -eq 5 ] || fail "the table has not every job"
  echo "ok: a sweep with two failing jobs, and a rerun that skips the done ones"
  ;;
sweep_killed_rank)
  # Jobs long enough that rank 1 still holds one when it is killed.
  : > "$work/slow.sweep"
  for seed in 1 2 3 4 5; do
    echo "$scene --width 96 --height 72 --spp 16 --threads 1 --k 2 --seed $seed" >> "$work/slow.sweep"
  done
  export TRACELAB_MPI_TIMEOUT=3
  set +e
  # --enable-recovery: mpirun keeps the other ranks running when one dies.
  timeout 60 mpirun --enable-recovery -np 3 "$exe" bench --sweep "$work/slow.sweep" \
    --out "$work/results" > "$work/first.txt" 2> "$work/first.err" &
  launcher=$!
  for _ in $(seq 600); do grep -q -- "-> rank 1" "$work/first.err" 2>/dev/null && break; sleep 0.1; done
  pid=$(rank_pid 1 "$work/slow.sweep") || fail "no rank 1 running"
  kill -9 "$pid"
  wait "$launcher"
  status=$?
  set -e
  # (mpirun --enable-recovery reports 0 whatever the ranks' exit status: the table tells.)
  [ "$status" -ne 124 ] || { cat "$work/first.err"; ps -ef | grep "[s]low.sweep"; fail "the sweep hung after a killed rank"; }
  grep -q '| not done |.*rank 1 went silent' "$work/first.txt" ||
    { cat "$work/first.txt" "$work/first.err"; fail "no 'not done' row for rank 1's job"; }
  done_first=$(grep -c '| done |' "$work/first.txt")
  run_np 3 bench --sweep "$work/slow.sweep" --out "$work/results" > "$work/second.txt" 2> "$work/second.err" ||
    { cat "$work/second.txt" "$work/second.err"; fail "the rerun failed"; }
  grep -q "$done_first done before" "$work/second.err" || fail "the rerun did not skip the done jobs"
  [ "$(grep -c '| done |' "$work/second.txt")" -eq 5 ] || fail "the rerun did not finish every job"
  echo "ok: a killed rank's job is not done, and the rerun does it ($done_first done before)"
  ;;
render_killed_rank)
  export TRACELAB_MPI_TIMEOUT=3
  flags=(--width 128 --height 96 --spp 64 --threads 1)
  # The default mpirun: it ends the job when a rank dies. (Under
  # --enable-recovery rank 0 names the silent rank, but a rank already in
  # MPI_Finalize may then keep mpirun waiting: docs/design/distributed.md.)
  for recovery in ""; do
    set +e
    # shellcheck disable=SC2086
    timeout 120 mpirun $recovery -np 3 "$exe" render "$scene" "${flags[@]}" -o "$work/killed.png" \
      > "$work/out.txt" 2> "$work/err.txt" &
    launcher=$!
    pid=""
    for _ in $(seq 600); do pid=$(rank_pid 1 "$work/killed.png") && break; sleep 0.1; done
    [ -n "$pid" ] || fail "no rank 1 running"
    sleep 0.5
    kill -9 "$pid"
    wait "$launcher"
    status=$?
    set -e
    # mpirun --enable-recovery exits 0 whatever the ranks' status; the message tells.
    [ "$status" -ne 124 ] || fail "mpirun $recovery: the render hung after a killed rank"
    [ -n "$recovery" ] || [ "$status" -ne 0 ] || fail "mpirun: exit 0 after a killed rank"
    [ ! -e "$work/killed.png" ] || fail "an incomplete frame was written"
    if [ -n "$recovery" ]; then
      grep -q "render failed: rank 1 of 3 sent nothing" "$work/err.txt" ||
        { cat "$work/err.txt"; fail "no message naming the silent rank"; }
    else
      grep -qi "rank 1.*exited on signal 9\|killed" "$work/err.txt" || { cat "$work/err.txt"; fail "no message from mpirun"; }
    fi
    echo "ok: mpirun ${recovery:-(default)}: a killed rank fails the render (exit $status)"
  done
  ;;
*)
  echo "unknown case $case_name"; exit 2 ;;
esac
