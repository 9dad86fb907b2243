#!/usr/bin/env bash
# `make sanitize`: the whole CTest suite under ASan+UBSan, then the threaded
# paths under TSan (README "Fuzzing and sanitizers").
#
#   build-asan/  clang 14, -DSVP_SANITIZE=address,undefined -DSVP_FUZZ=ON
#                -DSVP_TLM_CHECK=ON (-fno-sanitize-recover=undefined): every
#                test of `make test`, each TLM-2.0 call through the base-
#                protocol checker (svp/vp/tlm_check.h; no tree of its own:
#                CI time); the same tree builds the fuzz targets of `make fuzz`
#   build-tsan/  clang 14, -DSVP_SANITIZE=thread: the tests that run threads
#                (golden sections, the SGM blocks' workers, sweeps), TSAN_TESTS
#
#   scripts/sanitize.sh [--asan-only | --tsan-only | --configure-only]
#   BUILD_ASAN, BUILD_TSAN   build trees
#   TSAN_TESTS               ctest -R regex of the TSan run
#   TSAN_TARGETS             the executables the TSan tree builds (those TSAN_TESTS run)
#   ASAN_EXCLUDE             ctest -E regex of the ASan run (timed tests)
#   JOBS                     build parallelism (default: cores)
#   CTEST_JOBS               tests at once (default: JOBS + 1, below)
#
# Run-time options and suppressions are compiled into the executables
# (sanitizers/defaults.cpp, sanitizers/*.supp), so `ctest` in either tree
# alone behaves the same.
set -euo pipefail
cd "$(dirname "$0")/.."
BA=${BUILD_ASAN:-build-asan}
BT=${BUILD_TSAN:-build-tsan}
JOBS=${JOBS:-$(nproc)}
# ctest runs one test more than there are cores: the suites' long tests wait much of their
# time (the Slurm tests on slurmctld and their polls, sweeps on their children, tests on
# a stopped process), and with one test per core a core sat idle meanwhile (the ASan suite
# used 72 % of 2 cores: 937 s at -j2, 787 s at -j3, every test passed; issue 23 item 3)
CTEST_JOBS=${CTEST_JOBS:-$((JOBS + 1))}
CXX14=${SVP_CLANG:-clang++-14}
# new trees with Ninja when there is one (the Makefile's reason: both cores busy); a tree keeps its generator
if [ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja >/dev/null; then export CMAKE_GENERATOR=Ninja; fi
# Threads in the project: the golden model's sections (parallel_for in
# models/golden/src/sgm.cpp: Targets/Sgm*, Sgm*, Scene.GoldenSgm*), the SGM
# blocks' workers beside the SystemC kernel (models/sgm/sgm_block.cpp: every
# simulation: BitExact, Figures, Latency, Vga, Faults, Topology), and sweeps
# (cli_sweep*, fuzz_seeds.sweep_*: forked children, each with worker threads).
# Not cli_sweep_slurm (144 s under TSan): its stereo-vp processes are the shards and the
# merge cli_sweep runs under TSan too (--shard 1/2, 2/2, merge), and the Slurm side is
# sbatch and a polling loop without threads of its own; ASan still runs it.
TSAN_TESTS=${TSAN_TESTS:-'^(Targets/Sgm|Sgm|Scene\.GoldenSgm|Scene\.RawFrames|BitExact\.|Figures\.|Latency\.|Vga\.|Faults\.|Topology|cli_sweep($|_hardening|_parallel|_quality)|fuzz_seeds)'}
# The executables those tests run, the only ones the TSan tree builds (issue 23
# item 3: the rest of the tree took half its build time and ran nothing). A
# test whose executable is missing fails as "not found", so a test added to
# TSAN_TESTS from another executable shows up here rather than passing unrun.
TSAN_TARGETS=${TSAN_TARGETS:-golden_tests model_tests vp_tests stereo-vp svp-fuzz-replay svp-fuzz-seeds}
# Left out under ASan: the README's task table (docs_readme_tasks: it checks the landing page's
# commands against the tool, runs the Python module, which is not built under a sanitizer, and
# every binary it runs is under ASan in the tests of its own command)
ASAN_EXCLUDE=${ASAN_EXCLUDE:-'^docs_readme_tasks$'}

mode=all
case "${1:-}" in
  --asan-only) mode=asan ;;
  --tsan-only) mode=tsan ;;
  --configure-only) mode=configure ;;
  "") ;;
  *) echo "usage: scripts/sanitize.sh [--asan-only|--tsan-only|--configure-only]" >&2; exit 2 ;;
esac
command -v "$CXX14" >/dev/null || { echo "sanitize: $CXX14 not found (scripts/install-deps.sh --sanitizers)" >&2; exit 1; }

configure() {  # tree, sanitizers, extra cmake args (-DNAME=VALUE, each checked in the cache)...
  local b=$1 s=$2 a stale=0; shift 2
  [ -f "$b/CMakeCache.txt" ] && grep -q "^SVP_SANITIZE:STRING=$s\$" "$b/CMakeCache.txt" || stale=1
  for a in "$@"; do  # an older tree configured without an option is configured again
    a=${a#-D}
    [ "$stale" = 1 ] || grep -q "^${a%%=*}:[A-Z]*=${a#*=}\$" "$b/CMakeCache.txt" || stale=1
  done
  if [ "$stale" = 1 ]; then
    cmake -S . -B "$b" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$CXX14" -DSVP_SANITIZE="$s" "$@" >/dev/null
  fi
}

step() {  # name, command...: runs and prints the wall time
  local name=$1 t0=$SECONDS; shift
  echo "sanitize: $name ..."
  "$@"
  echo "sanitize: $name: $((SECONDS - t0)) s"
}

if [ "$mode" != tsan ]; then
  configure "$BA" address,undefined -DSVP_FUZZ=ON -DSVP_TLM_CHECK=ON
fi
if [ "$mode" = configure ]; then
  exit 0
fi

if [ "$mode" = all ] || [ "$mode" = asan ]; then
  step "ASan+UBSan build ($BA)" cmake --build "$BA" -j "$JOBS"
  (cd "$BA" && step "ASan+UBSan: whole suite" ctest --output-on-failure -j "$CTEST_JOBS" -E "$ASAN_EXCLUDE")
fi
if [ "$mode" = all ] || [ "$mode" = tsan ]; then
  configure "$BT" thread
  # shellcheck disable=SC2086  # (a list of target names)
  step "TSan build ($BT: $TSAN_TARGETS)" cmake --build "$BT" -j "$JOBS" --target $TSAN_TARGETS
  (cd "$BT" && step "TSan: threaded tests" ctest --output-on-failure -j "$CTEST_JOBS" -R "$TSAN_TESTS")
fi
