#!/usr/bin/env bash
# The arithmetic knobs sgm.cost_bits and sgm.paths on the command line
# (README "Arithmetic knobs"):
#  - `match` and `run` compute the same disparity with the same keys, on the
#    built-in scene rectified by `remap` (run takes the pair as rectified frames);
#  - the SPEC values spelled out give the default output, bit for bit;
#  - a set of paths is stored in its canonical spelling (report.json, keys, sweep.csv)
#    and a sweep takes the keys as axes;
#  - bad values are refused in one line, exit 2, by run, match and sweep.
#
# usage: bash arith_knobs.sh /path/to/stereo-vp
set -u
SVP=$(readlink -f "${1:?usage: arith_knobs.sh STEREO_VP}")
[ -x "$SVP" ] || { echo "not executable: $SVP"; exit 2; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 2

# Debian's python3 has python3-opencv and numpy (a pyenv/conda python3 earlier on PATH may not)
PY=python3
[ -x /usr/bin/python3 ] && PY=/usr/bin/python3

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

# same_pixels A B: the two 8-bit images are equal pixel for pixel (python3-opencv)
same_pixels() {
    "$PY" - "$1" "$2" <<'EOF'
import sys, cv2, numpy as np
a = cv2.imread(sys.argv[1], cv2.IMREAD_UNCHANGED); b = cv2.imread(sys.argv[2], cv2.IMREAD_UNCHANGED)
if a is None or b is None or a.shape != b.shape: print("unreadable or other size"); sys.exit(1)
n = int(np.count_nonzero(a != b))
if n: print(f"{n} pixels differ"); sys.exit(1)
EOF
}

# a rectified pair: the built-in scene's camera frames through the remap maps the run decoded
"$SVP" run --frames 1 --out base > /dev/null 2>&1 || { echo "FAIL: cannot make the base run"; exit 1; }
for s in left right; do
    "$SVP" remap --in base/camera_${s}_0000.png --map base/remap_${s}_map.yml --out $s.png 2> err.txt ||
        { echo "FAIL: remap $s: $(cat err.txt)"; exit 1; }
done

# match_vs_run NAME SETS...: `match` = `run` disparity with the same --set keys
match_vs_run() {
    local name=$1; shift
    local sets=()
    for kv in "$@"; do sets+=(--set "$kv"); done
    rm -rf "r_$name"
    if ! "$SVP" match --left left.png --right right.png "${sets[@]}" --out "m_$name.png" 2> err.txt; then
        fail "$name: match: $(cat err.txt)"; return
    fi
    if ! "$SVP" run --left left.png --right right.png "${sets[@]}" --frames 1 --out "r_$name" > /dev/null 2> err.txt; then
        fail "$name: run: $(cat err.txt)"; return
    fi
    local why
    if why=$(same_pixels "m_$name.png" "r_$name/disparity_0000.png"); then ok "$name: match = run ($*)"
    else fail "$name: match and run differ: $why"; fi
}

match_vs_run bits6 sgm.cost_bits=6
match_vs_run bits5_paths sgm.cost_bits=5 sgm.paths=t+l
match_vs_run one_path sgm.paths=tr
match_vs_run board_knobs sgm.census_compare=le sgm.shift_scope=total sgm.cost_bits=7 sgm.paths=l+tl+t
match_vs_run spec sgm.cost_bits=8 sgm.paths=tr+t+tl+l

# the SPEC values spelled out are the default, bit for bit; a knob changes the output
"$SVP" match --left left.png --right right.png --out m_default.png 2> err.txt || fail "default match: $(cat err.txt)"
if why=$(same_pixels m_default.png m_spec.png); then ok "cost_bits=8, all paths = the default output"
else fail "cost_bits=8 + all paths differ from the default: $why"; fi
if same_pixels m_default.png m_bits6.png > /dev/null; then fail "sgm.cost_bits=6 changes nothing"
else ok "sgm.cost_bits=6 changes the output"; fi
if same_pixels m_bits5_paths.png m_bits6.png > /dev/null; then fail "sgm.paths changes nothing"
else ok "sgm.paths changes the output"; fi

# canonical spelling: report.json and the run's summary line
if "$PY" -c "import json,sys; c=json.load(open('r_bits5_paths/report.json'))['config']; sys.exit(0 if c['sgm.paths']=='l+t' and c['sgm.cost_bits']=='5' else 1)"; then
    ok "report.json holds sgm.paths = l+t for t+l"
else fail "report.json: sgm.paths is not the canonical l+t"; fi
"$SVP" run --left left.png --right right.png --set sgm.paths=t+l --set sgm.cost_bits=5 --frames 1 --out r_sum > sum.txt 2>&1
grep -q "5-bit costs, paths l+t" sum.txt && ok "the summary names the knobs" || fail "summary: $(head -1 sum.txt)"
"$SVP" keys | grep -q "^sgm.paths  *l+tl+t+tr " && ok "keys lists sgm.paths" || fail "keys does not list sgm.paths"
"$SVP" keys | grep -q "^sgm.cost_bits  *8  *\[5, 8\]" && ok "keys lists sgm.cost_bits" || fail "keys does not list sgm.cost_bits"

# a sweep over both keys: canonical values in sweep.csv, BRAM falls with the bits
if "$SVP" sweep --grid sgm.paths=tr+t+tl+l,l,t+l --grid sgm.cost_bits=8,6 --set image.width=160 --set image.height=96 \
        --set sgm.disparities=32 --frames 1 --jobs 2 --out sw > sw.txt 2>&1; then
    if "$PY" - sw/sweep.csv <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 6, len(rows)
assert sorted({r["sgm.paths"] for r in rows}) == ["l", "l+t", "l+tl+t+tr"], {r["sgm.paths"] for r in rows}
bram = {(r["sgm.paths"], r["sgm.cost_bits"]): float(r["resources.bram18k"]) for r in rows}
assert bram[("l+tl+t+tr", "6")] < bram[("l+tl+t+tr", "8")], bram
assert bram[("l", "8")] < bram[("l+t", "8")] == bram[("l+tl+t+tr", "8")], bram
EOF
    then ok "sweep over sgm.paths x sgm.cost_bits: canonical values, BRAM follows"
    else fail "sweep.csv: $(head -c 300 sw/sweep.csv | tr '\n' '|')"; fi
else fail "sweep: $(tail -3 sw.txt | tr '\n' '|')"; fi

# refusals: exit 2, one line naming the key
expect_refused() {
    local name=$1 word=$2; shift 2
    "$SVP" "$@" > out.txt 2> err.txt
    local rc=$? lines
    lines=$(awk 'END { print NR }' err.txt)
    if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -qF -- "$word" err.txt; then ok "$name: $(cat err.txt)"
    else fail "$name: rc $rc, $lines lines: $(head -c 300 err.txt | tr '\n' '|')"; fi
}
expect_refused run-bits-4 "sgm.cost_bits = 4 is out of range [5, 8]" run --set sgm.cost_bits=4 --out o
expect_refused run-bits-9 "sgm.cost_bits = 9 is out of range [5, 8]" run --set sgm.cost_bits=9 --out o
expect_refused run-bits-frac "sgm.cost_bits = 6.5 must be a whole number" run --set sgm.cost_bits=6.5 --out o
expect_refused match-bits-4 "sgm.cost_bits = 4 is out of range [5, 8]" match --left left.png --right right.png --set sgm.cost_bits=4 --out o.png
expect_refused match-bits-text "sgm.cost_bits" match --left left.png --right right.png --set sgm.cost_bits=six --out o.png
expect_refused run-paths-empty "sgm.paths = ''" run --set sgm.paths= --out o
expect_refused run-paths-unknown "'x' is not a path" run --set sgm.paths=l+x --out o
expect_refused run-paths-twice "path 't' is given twice" run --set sgm.paths=t+l+t --out o
expect_refused run-paths-comma "is not a path" run --set sgm.paths=l,t --out o
expect_refused match-paths-trailing "an empty path name" match --left left.png --right right.png --set sgm.paths=l+ --out o.png
expect_refused sweep-paths-repeat "value 'l+t' is given twice" sweep --grid sgm.paths=t+l,l+t --out o
expect_refused sweep-bits-4 "sgm.cost_bits = 4" sweep --grid sgm.cost_bits=8,4 --out o
[ ! -e o ] && [ ! -e o.png ] || fail "a refused command wrote its output"

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "all passed"
