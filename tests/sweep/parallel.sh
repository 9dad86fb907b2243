#!/usr/bin/env bash
# The README's GNU parallel recipe for a sweep split over processes or hosts
# (issue 12): shards run by `parallel`, joined by `sweep --merge`, give the
# same sweep.csv as the sweep run in one go.
set -uo pipefail
VP=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v parallel > /dev/null || fail "GNU parallel is not installed (scripts/install-deps.sh installs it)"
cd "$T" || exit 1
G=(--set image.width=320 --set image.height=240 --frames 2 --grid sgm.blocks=1,2,3 --grid pl.clock_mhz=100,150)
# --- the recipe, as in the README
mkdir -p shards
parallel --halt now,fail=1 -j 2 "$VP" sweep "${G[@]}" --jobs 1 --shard {}/3 --out shards/{} ::: 1 2 3 2> parallel.log ||
    fail "parallel shards failed: $(tail -3 parallel.log)"
"$VP" sweep --merge shards/* --out merged 2> merge.log || fail "merge failed: $(cat merge.log)"
# ---
"$VP" sweep "${G[@]}" --out local 2> local.log || fail "local sweep failed: $(cat local.log)"
cmp -s merged/sweep.csv local/sweep.csv || fail "merged shards differ from the local sweep: $(diff merged/sweep.csv local/sweep.csv | head -5)"
[ "$(wc -l < merged/sweep.csv)" -eq 7 ] || fail "expected 6 points: $(cat merged/sweep.csv)"
echo "ok: 3 shards through GNU parallel, merged: sweep.csv identical to the local sweep"
