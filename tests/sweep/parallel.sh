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

# --- --points: a subset of the same sweep (explore --slurm's tasks run so); its rows are the
# full sweep's rows, and a plain sweep into that folder runs only the rest
"$VP" sweep "${G[@]}" --points 4,1 --out some 2> some.log || fail "--points: $(cat some.log)"
[ "$(cut -d, -f1,2 some/sweep.csv | tail -n +2 | tr '\n' ' ')" = "1,150 3,100 " ] || fail "--points 4,1: $(cat some/sweep.csv)"
diff <(sed -n '1p;3p;6p' local/sweep.csv) some/sweep.csv > /dev/null || fail "--points rows differ from the full sweep's: $(diff <(sed -n '1p;3p;6p' local/sweep.csv) some/sweep.csv)"
"$VP" sweep "${G[@]}" --out some 2> rest.log || fail "completing a --points folder: $(cat rest.log)"
grep -q "skipped 2 of 6 points" rest.log || fail "the plain sweep ran the --points again: $(head -2 rest.log)"
cmp -s some/sweep.csv local/sweep.csv || fail "completed --points folder differs from the local sweep"
for bad in 6 1,1 a 1, -1; do
    "$VP" sweep "${G[@]}" --points "$bad" --out bad 2> bad.err && fail "--points $bad accepted"
    [ "$(wc -l < bad.err)" -eq 1 ] && grep -q -- "--points" bad.err && [ ! -e bad ] || fail "--points $bad: $(cat bad.err)"
done
echo "ok: --points runs a subset of the sweep's rows; a plain sweep completes the folder; bad lists refused"
