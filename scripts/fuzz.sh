#!/usr/bin/env bash
# `make fuzz`: builds the libFuzzer targets (clang, ASan+UBSan, -DSVP_FUZZ=ON in
# build-asan/, the tree `make sanitize` uses too), makes the seed corpora from
# the project's own files, and runs every target for a bounded time. Fails on
# any crash, sanitizer report, broken bad-input rule (fuzz/fuzz_common.h),
# timeout (> FUZZ_TIMEOUT s for one input), leak or memory over FUZZ_RSS_MB.
#
#   scripts/fuzz.sh [TARGET...]      default: every target of fuzz/CMakeLists.txt
#   FUZZ_SECONDS=30                  per target (-max_total_time)
#   FUZZ_TIMEOUT=10 FUZZ_RSS_MB=2048 per input
#   FUZZ_PARALLEL=1                  targets run at once (each is one process)
#   FUZZ_KEEP_GOING=1                don't stop a target at its first finding
#                                    (libFuzzer -fork=1 -ignore_*: collects several)
#   BUILD_ASAN=build-asan            build tree
#   FUZZ_SEED=N                      reproducible run (CI): libFuzzer -seed=N and a fixed
#                                    number of inputs per target (CI_RUNS below, ~20 s each
#                                    on a 2-core AMD EPYC), FUZZ_SECONDS only as a cap. The
#                                    same tree and seed explore nearly the same inputs (fixed
#                                    scratch paths, -reload=0; long runs still part, README
#                                    "Fuzzing and sanitizers"), so CI fails on a defect, not on
#                                    the luck of a random seed; `make fuzz` without it explores
#                                    (a new seed every run).
#
# A finding is left in BUILD/fuzz/findings/TARGET/ (crash-*, timeout-*,
# leak-*, oom-*) and printed with the command that replays it. To keep it
# fixed for good: copy it to fuzz/regressions/TARGET/ (fuzz/regressions/TARGET/open/
# while the defect is not fixed yet); CTest replays every file there.
set -uo pipefail
cd "$(dirname "$0")/.."
B=${BUILD_ASAN:-build-asan}
SECONDS_PER=${FUZZ_SECONDS:-30}
TIMEOUT=${FUZZ_TIMEOUT:-10}
RSS=${FUZZ_RSS_MB:-2048}
PAR=${FUZZ_PARALLEL:-1}
SEED=${FUZZ_SEED:-}
# inputs per target in a seeded run (FUZZ_SEED): ~20 s each at the rates measured here
declare -A CI_RUNS=([calibration]=40000 [hwh]=15000 [image]=120000 [map]=20000 [map_words]=150000
                    [platform_yaml]=5000 [scenario]=250 [sequence]=300000 [set]=8000 [sweep_merge]=7000
                    [sweep_resume]=350)
JOBS=${JOBS:-$(nproc)}
SHARED=${SVP_SHARED_DIR:-../shared}

bash scripts/sanitize.sh --configure-only || exit 1
cmake --build "$B" -j "$JOBS" --target svp-fuzz-all >/dev/null || {
  echo "fuzz: build failed" >&2; exit 1; }

F=$B/fuzz
TARGETS=("$@")
if [ ${#TARGETS[@]} -eq 0 ]; then
  for f in "$F"/svp-fuzz-*; do
    n=${f##*/svp-fuzz-}
    case $n in replay|seeds|fake-run|all) continue ;; esac
    [ -x "$f" ] && TARGETS+=("$n")
  done
fi

"$F/svp-fuzz-seeds" "$F/seeds" "$SHARED" 2>"$F/seeds.log" || { cat "$F/seeds.log" >&2; exit 1; }
# scratch files of the harnesses: one tmpfs folder per `make fuzz`, removed at the end.
# Seeded (FUZZ_SEED): one fixed folder per target, the same on every machine, since the
# paths reach the code's messages and libFuzzer's compare feedback (fuzz_common.cpp
# scratch); a lock makes a second seeded run on the same machine wait for the first.
if [ -n "$SEED" ]; then
  SCRATCH_ROOT=${FUZZ_TMP:-/dev/shm}
  [ -d "$SCRATCH_ROOT" ] && [ -w "$SCRATCH_ROOT" ] || SCRATCH_ROOT=/tmp
  SCRATCH=$SCRATCH_ROOT/svp-fuzz-seeded
  exec 9>"$SCRATCH_ROOT/svp-fuzz-seeded.lock"
  if ! flock -n 9; then
    echo "fuzz: another seeded run holds $SCRATCH_ROOT/svp-fuzz-seeded.lock; waiting for it" >&2
    flock 9
  fi
  rm -rf "$SCRATCH" && mkdir -p "$SCRATCH"
else
  SCRATCH=$(mktemp -d "${FUZZ_TMP:-/dev/shm}/svp-fuzz-run.XXXXXX" 2>/dev/null || mktemp -d)
fi
trap 'rm -rf "$SCRATCH"' EXIT

run_one() {
  local t=$1 corpus=$F/corpus/$1 out=$F/findings/$1 log=$F/logs/$1.log
  mkdir -p "$corpus" "$out" "$F/logs"
  rm -f "$out"/crash-* "$out"/timeout-* "$out"/leak-* "$out"/oom-* "$out"/slow-unit-*
  local extra=()
  [ -f "$F/seeds/$t.dict" ] && extra+=(-dict="$F/seeds/$t.dict")
  [ "${FUZZ_KEEP_GOING:-0}" = 1 ] && extra+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  if [ -n "$SEED" ]; then
    # reproducible: a fresh corpus (the seeds only), a fixed seed and number of inputs
    rm -rf "$corpus" && mkdir -p "$corpus"
    # -reload=0: libFuzzer rereads the corpus folder every second by default, which makes
    # the inputs it tries depend on the machine's speed (two runs with one seed differed)
    extra+=(-seed="$SEED" -runs="${CI_RUNS[$t]:-10000}" -reload=0)
  fi
  local t0=$SECONDS rc=0
  # -close_fd_mask=3: the targets' own stdout/stderr (warnings of the code under
  # test) are silenced; libFuzzer's and the sanitizers' reports, and the
  # harness's broken-rule line, still reach the log.
  local tmp=$SCRATCH fixed=0
  if [ -n "$SEED" ]; then tmp=$SCRATCH/$t fixed=1; mkdir -p "$tmp"; fi
  SVP_FUZZ_TMP="$tmp" SVP_FUZZ_FIXED_DIR=$fixed "$F/svp-fuzz-$t" -max_total_time="$SECONDS_PER" -timeout="$TIMEOUT" -rss_limit_mb="$RSS" \
    -close_fd_mask=3 -print_final_stats=1 -artifact_prefix="$out/" "${extra[@]}" "$corpus" "$F/seeds/$t" >"$log" 2>&1 || rc=$?
  local found
  found=$(ls "$out" 2>/dev/null | grep -E '^(crash|timeout|leak|oom)-' || true)
  local execs
  execs=$(grep -E '^stat::number_of_executed_units' "$log" | tail -1 | awk '{print $2}')
  if [ $rc -ne 0 ] || [ -n "$found" ]; then
    echo "fuzz: $t: FAILED (exit $rc, ${execs:-?} inputs, $((SECONDS - t0)) s; log $log)"
    grep -E 'ERROR: |svp-fuzz: |SUMMARY: ' "$log" | sort -u | head -5 | sed 's/^/    /'
    for a in $found; do echo "    finding: $out/$a   (replay: $B/fuzz/svp-fuzz-replay $t $out/$a)"; done
    return 1
  fi
  echo "fuzz: $t: ok (${execs:-?} inputs in $((SECONDS - t0)) s, corpus $(ls "$corpus" | wc -l) files)"
}

failed=0
pids=()
names=()
for t in "${TARGETS[@]}"; do
  if [ "$PAR" -le 1 ]; then
    run_one "$t" || failed=$((failed + 1))
  else
    run_one "$t" & pids+=($!); names+=("$t")
    if [ ${#pids[@]} -ge "$PAR" ]; then
      wait "${pids[0]}" || failed=$((failed + 1)); pids=("${pids[@]:1}")
    fi
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=$((failed + 1)); done
if [ $failed -ne 0 ]; then
  echo "fuzz: $failed of ${#TARGETS[@]} target(s) found something (see above; fuzz/regressions/README.md says how to keep a finding)"
  exit 1
fi
if [ -n "$SEED" ]; then echo "fuzz: ${#TARGETS[@]} target(s), seed $SEED, a fixed number of inputs each (at most ${SECONDS_PER} s): nothing found"
else echo "fuzz: ${#TARGETS[@]} target(s), ${SECONDS_PER} s each: nothing found"; fi
