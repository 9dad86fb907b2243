#!/usr/bin/env bash
# End-to-end test of `stereo-vp sweep` (SPEC section 12). Usage: sweep.sh path/to/stereo-vp
set -u
VP=${1:?usage: sweep.sh path/to/stereo-vp}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
ok() { echo "ok: $*"; }
# column NAME of every data row of a CSV (our values hold no quoted commas)
col() {
    awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; if (!c) exit 3; next } { print $c }' "$1"
}
SMALL=(--set image.width=320 --set image.height=240 --frames 2 --jobs 2)

# --- 1. small sweep of sgm.blocks: columns, progress, fps rises with blocks
"$VP" sweep "${SMALL[@]}" --grid sgm.blocks=1,2,3 --out "$T/blocks" 2> "$T/blocks.log" || { cat "$T/blocks.log"; fail "small sweep exited non-zero"; }
CSV="$T/blocks/sweep.csv"
[ -f "$CSV" ] && [ -f "$T/blocks/sweep.json" ] || fail "sweep.csv / sweep.json not written"
[ "$(wc -l < "$CSV")" -eq 4 ] || fail "expected a header and 3 rows in sweep.csv, got: $(cat "$CSV")"
HEADER=$(head -1 "$CSV")
[ "${HEADER%%,*}" = sgm.blocks ] || fail "first column should be the swept key sgm.blocks: $HEADER"
for c in sgm.blocks fps latency_ms.min latency_ms.mean latency_ms.max resources.bram18k resources.bram36 \
         resources.bram_pct resources.lut resources.ff resources.dsp power_w.pl power_w.ps power_w.total feasible reason; do
    col "$CSV" "$c" > /dev/null || fail "sweep.csv has no column $c: $HEADER"
done
grep -qi 'wall' <<< "$HEADER" && fail "wall-clock time must not be in the CSV: $HEADER"
[ "$(col "$CSV" sgm.blocks | tr '\n' ' ')" = "1 2 3 " ] || fail "rows not in grid order: $(col "$CSV" sgm.blocks)"
col "$CSV" fps | awk 'NR > 1 && !($1 > prev * 1.2) { bad = 1 } { if ($1 <= 0) bad = 1; prev = $1 } END { exit bad }' ||
    fail "fps does not rise with sgm.blocks: $(col "$CSV" fps | tr '\n' ' ')"
[ "$(col "$CSV" feasible | sort -u)" = true ] || fail "320x240 points should all fit: $(col "$CSV" feasible)"
grep -Eq '^\[3/3\] sgm\.blocks=[0-9]+: [0-9.]+ fps' "$T/blocks.log" || fail "no progress line [3/3] ...: N fps on stderr: $(cat "$T/blocks.log")"
# progress: elapsed time on every line, an ETA on all but the last (issue 12)
grep -Eq '^\[1/3\] .* fps \([0-9]+ s, ETA [0-9]+ s\)$' "$T/blocks.log" || fail "no elapsed/ETA on [1/3]: $(cat "$T/blocks.log")"
grep -Eq '^\[3/3\] .* fps \([0-9]+ s\)$' "$T/blocks.log" || fail "[3/3] must show the elapsed time and no ETA: $(cat "$T/blocks.log")"
for p in fps_vs_sgm_blocks.png power_vs_fps.png bram36_vs_sgm_blocks.png summary_vs_sgm_blocks.png summary_vs_sgm_blocks.svg sweep-plots.gp; do
    if command -v gnuplot > /dev/null; then
        [ -s "$T/blocks/$p" ] || fail "plot $p not written"
    fi
done
if command -v gnuplot > /dev/null; then
    # the summary: six panels, the camera's rate and the device capacity as reference lines
    for w in throughput "total power" "energy per frame" "latency, capture to display" "BRAM used" "LUTs used" "camera rate" "device capacity"; do
        grep -q "$w" "$T/blocks/summary_vs_sgm_blocks.svg" || fail "summary_vs_sgm_blocks.svg has no '$w'"
    done
    # the kept script reruns as it is, beside the data, and makes the same files
    mkdir "$T/replot" && cp "$T/blocks/sweep-plots.gp" "$T/replot/"
    (cd "$T/replot" && gnuplot sweep-plots.gp) 2> "$T/replot.log" || fail "gnuplot sweep-plots.gp failed: $(cat "$T/replot.log")"
    for p in fps_vs_sgm_blocks.png summary_vs_sgm_blocks.png summary_vs_sgm_blocks.svg power_vs_fps.png; do
        [ -s "$T/replot/$p" ] || fail "sweep-plots.gp did not make $p"
    done
fi
ok "small sweep: $(col "$CSV" fps | tr '\n' ' ')fps"

# --- 2. resume: a second run skips the done points and keeps the results
cp "$CSV" "$T/blocks.csv.first"
"$VP" sweep "${SMALL[@]}" --grid sgm.blocks=1,2,3 --out "$T/blocks" 2> "$T/resume.log" || fail "resumed sweep exited non-zero"
grep -q 'skipped 3 of 3 points' "$T/resume.log" || fail "second run did not say it skipped the 3 done points: $(cat "$T/resume.log")"
grep -q '^\[' "$T/resume.log" && fail "second run re-ran points: $(cat "$T/resume.log")"
cmp -s "$CSV" "$T/blocks.csv.first" || fail "resumed sweep changed sweep.csv"
# an extended grid runs only the new point
"$VP" sweep "${SMALL[@]}" --grid sgm.blocks=1,2,3,4 --out "$T/blocks" 2> "$T/extend.log" || fail "extended sweep exited non-zero"
grep -q 'skipped 3 of 4 points' "$T/extend.log" || fail "extended sweep did not skip the 3 done points: $(cat "$T/extend.log")"
[ "$(grep -c '^\[' "$T/extend.log")" -eq 1 ] || fail "extended sweep should run exactly 1 point: $(cat "$T/extend.log")"
[ "$(col "$CSV" sgm.blocks | tr '\n' ' ')" = "1 2 3 4 " ] || fail "extended sweep rows: $(col "$CSV" sgm.blocks)"
ok "resume skips done points"

# --- 3. bad grid: one line naming the problem, non-zero exit, nothing written
bad() {
    local what=$1 expect=$2; shift 2
    rm -rf "$T/bad"
    "$VP" sweep "${SMALL[@]}" "$@" --out "$T/bad" > "$T/bad.out" 2> "$T/bad.err" && fail "$what: accepted"
    [ "$(wc -l < "$T/bad.err")" -eq 1 ] || fail "$what: expected one line on stderr, got: $(cat "$T/bad.err")"
    grep -q -- "$expect" "$T/bad.err" || fail "$what: message does not name '$expect': $(cat "$T/bad.err")"
    [ -e "$T/bad" ] && fail "$what: output folder written"
    ok "$what refused: $(cat "$T/bad.err")"
}
bad "unknown grid key" "sgm.nosuch" --grid sgm.blocks=1,2 --grid sgm.nosuch=1,2
bad "grid value out of range" "sgm.blocks" --grid sgm.blocks=1,0
bad "grid value not a number" "sgm.blocks" --grid sgm.blocks=1,two
bad "bad grid value in a later key" "pl.clock_mhz" --grid sgm.blocks=1,2 --grid pl.clock_mhz=100,9999
bad "grid without values" "sgm.blocks" --grid sgm.blocks=
bad "bad --set" "sgm.window" --set sgm.window=0 --grid sgm.blocks=1,2
bad "bad shard" "shard" --grid sgm.blocks=1,2 --shard 3/2

# --- 4. shards merged equal the whole sweep
G=(--grid sgm.blocks=1,2 --grid pl.clock_mhz=100,150)
"$VP" sweep "${SMALL[@]}" "${G[@]}" --out "$T/whole" 2> "$T/whole.log" || { cat "$T/whole.log"; fail "whole 4-point sweep failed"; }
"$VP" sweep "${SMALL[@]}" "${G[@]}" --shard 1/2 --out "$T/s1" 2> /dev/null || fail "shard 1/2 failed"
"$VP" sweep "${SMALL[@]}" "${G[@]}" --shard 2/2 --out "$T/s2" 2> /dev/null || fail "shard 2/2 failed"
[ "$(wc -l < "$T/s1/sweep.csv")" -eq 3 ] || fail "shard 1/2 should hold 2 points: $(cat "$T/s1/sweep.csv")"
"$VP" sweep --merge "$T/s2" "$T/s1" --out "$T/merged" 2> "$T/merge.log" || { cat "$T/merge.log"; fail "merge failed"; }
[ "$(wc -l < "$T/whole/sweep.csv")" -eq 5 ] || fail "whole sweep should have 4 rows"
cmp -s "$T/whole/sweep.csv" "$T/merged/sweep.csv" || fail "merged shards differ from the whole sweep:
$(diff "$T/whole/sweep.csv" "$T/merged/sweep.csv")"
rm -rf "$T/merged"
"$VP" sweep --merge "$T/s1" --out "$T/merged" 2> "$T/merge1.err" && fail "merge of an incomplete set of shards accepted"
[ -e "$T/merged" ] && fail "incomplete merge wrote output"
ok "2 shards merged equal the whole sweep"

# --- 5. Zedboard (640x480): too many blocks do not fit the BRAM; still reported
"$VP" sweep --frames 2 --jobs 2 --grid sgm.blocks=5,6,7 --out "$T/zed" 2> "$T/zed.log" || { cat "$T/zed.log"; fail "Zedboard sweep failed"; }
Z="$T/zed/sweep.csv"
[ "$(wc -l < "$Z")" -eq 4 ] || fail "infeasible points must not be dropped: $(cat "$Z")"
paste -d' ' <(col "$Z" sgm.blocks) <(col "$Z" feasible) <(col "$Z" reason | tr ' ' '_') <(col "$Z" fps) <(col "$Z" resources.bram36) > "$T/zed.txt"
read -r b f r fps bram < <(sed -n 1p "$T/zed.txt")
[ "$f" = true ] || fail "the paper's 5 blocks should fit the Zedboard: $(cat "$T/zed.txt")"
read -r b f r fps bram < <(sed -n 3p "$T/zed.txt")
[ "$f" = false ] || fail "7 SGM blocks at 640x480 should not fit the XC7Z020: $(cat "$T/zed.txt")"
grep -q BRAM <<< "$r" || fail "the infeasible reason should name BRAM: $r"
[ -n "$fps" ] && [ -n "$bram" ] || fail "infeasible points still give resources and the predicted fps: $(cat "$T/zed.txt")"
grep -q '^\[.*sgm.blocks=7: .*infeasible' "$T/zed.log" || fail "progress line should flag the infeasible point: $(cat "$T/zed.log")"
ok "Zedboard: $(tr '\n' ';' < "$T/zed.txt")"

# --- 6. --json: stdout holds exactly one JSON document (issue 12), a run and a merge
"$VP" sweep "${SMALL[@]}" --grid sgm.blocks=1,2 --json --out "$T/json" > "$T/json.out" 2> "$T/json.log" || fail "sweep --json failed: $(cat "$T/json.log")"
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
"$PY" - "$T/json.out" <<'PYEOF' || fail "sweep --json stdout: $(cat "$T/json.out")"
import json, sys
j = json.load(open(sys.argv[1]))  # one document, nothing else (json.load refuses trailing text)
assert j["points"] == 2 and j["ok"] == 2 and j["ran"] == 2 and j["skipped"] == 0, j
assert j["csv"].endswith("sweep.csv") and "summary_vs_sgm_blocks.png" in j["plots"] or not j["plots"], j
PYEOF
"$VP" sweep --merge "$T/json" --json --out "$T/json-merged" > "$T/merge.out" 2> "$T/merge.log" || fail "sweep --merge --json failed: $(cat "$T/merge.log")"
"$PY" -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["points"] == 2 and j["merged_from"] == 1, j' "$T/merge.out" ||
    fail "sweep --merge --json stdout: $(cat "$T/merge.out")"
ok "--json: one document on stdout (run and merge)"
echo "all sweep tests passed"
