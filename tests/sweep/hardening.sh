#!/usr/bin/env bash
# Sweep hardening (issue 11): hostile record files on resume and --merge, merge
# validation, nothing written on failure, signals, retry of crashed points on
# resume, --frames range, write failures. Usage: hardening.sh path/to/stereo-vp
#
# The rule checked for every refusal: exit 2, one line on stderr naming the
# file (or option) and the problem, no signal, nothing written or left behind.
set -u
VP=${1:?usage: hardening.sh path/to/stereo-vp}
T=$(mktemp -d)
cleanup() {
    # never leave a sweep of ours running
    [ -n "${SWEEP_PID:-}" ] && kill -9 "$SWEEP_PID" 2> /dev/null
    rm -rf "$T"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
ok() { echo "ok: $*"; }
SMALL=(--set image.width=320 --set image.height=240 --frames 1 --jobs 2)
# hash of every file in a folder (names and contents), to prove it was not touched
snapshot() { (cd "$1" && find . -type f | LC_ALL=C sort | xargs -r sha256sum) 2> /dev/null; }
leftovers() { ls -a "$@" 2> /dev/null | grep -E '\.tmp-|\.partial|svp-sweep-' ; }

# refuse WHAT EXPECT DIR-THAT-MUST-STAY CMD...: exit 2, one line naming EXPECT, DIR unchanged
refuse() {
    local what=$1 expect=$2 keep=$3; shift 3
    local before after rc
    before=$(snapshot "$keep")
    timeout 60 "$@" > "$T/r.out" 2> "$T/r.err"
    rc=$?
    [ $rc -eq 2 ] || fail "$what: exit $rc, expected 2 (stderr: $(head -c 400 "$T/r.err"))"
    [ "$(wc -l < "$T/r.err")" -eq 1 ] || fail "$what: expected one line on stderr, got: $(head -c 600 "$T/r.err")"
    grep -q -- "$expect" "$T/r.err" || fail "$what: message does not name '$expect': $(cat "$T/r.err")"
    after=$(snapshot "$keep")
    [ "$before" = "$after" ] || fail "$what: $keep was changed"
    ok "$what: $(cat "$T/r.err")"
}

# --- a reference sweep of 4 points and its two shards
G=(--grid sgm.blocks=1,2 --grid pl.clock_mhz=100,150)
"$VP" sweep "${SMALL[@]}" "${G[@]}" --out "$T/ref" 2> "$T/ref.log" || { cat "$T/ref.log"; fail "reference sweep failed"; }
"$VP" sweep "${SMALL[@]}" "${G[@]}" --shard 1/2 --out "$T/s1" 2> /dev/null || fail "shard 1/2 failed"
"$VP" sweep "${SMALL[@]}" "${G[@]}" --shard 2/2 --out "$T/s2" 2> /dev/null || fail "shard 2/2 failed"
REC=sweep.jsonl
[ -f "$T/ref/$REC" ] || fail "no $REC (append-only records) in the sweep folder"

# --- 1. --frames must be 1..100000
for f in 0 -1 100001; do
    rm -rf "$T/fr"
    refuse "--frames $f" "frames" "$T/ref" "$VP" sweep "${SMALL[@]:0:4}" --frames "$f" --grid sgm.blocks=1 --out "$T/fr"
    [ -e "$T/fr" ] && fail "--frames $f: output folder created"
done

# --- 2. nesting 10^5 deep in the records, on resume and on --merge (was SIGSEGV)
deep() {  # deep FILE: a record whose config is nested 200000 deep
    python3 - "$1" <<'EOF'
import sys
d = 200000
open(sys.argv[1], "w").write('{"sweep": {}, "rows": [{"index": 0, "config": ' + "[" * d + "]" * d + "}]}\n")
EOF
}
mkdir -p "$T/deep_legacy" && deep "$T/deep_legacy/sweep.json"
refuse "resume over a sweep.json nested 2e5 deep" "sweep.json" "$T/deep_legacy" \
    "$VP" sweep "${SMALL[@]}" --grid sgm.blocks=1 --out "$T/deep_legacy"
refuse "merge of a sweep.json nested 2e5 deep" "sweep.json" "$T/deep_legacy" \
    "$VP" sweep --merge "$T/deep_legacy" "$T/s2" --out "$T/deep_merged"
[ -e "$T/deep_merged" ] && fail "failed merge created --out"
mkdir -p "$T/deep_new" && cp "$T/ref/$REC" "$T/deep_new/" &&
    python3 -c "import sys; d=200000; open(sys.argv[1],'a').write('{\"index\": 0, \"x\": ' + '{\"a\":' * d + '1' + '}' * d + '}\n')" "$T/deep_new/$REC"
refuse "resume over $REC nested 2e5 deep" "$REC" "$T/deep_new" "$VP" sweep "${SMALL[@]}" "${G[@]}" --out "$T/deep_new"
refuse "merge of $REC nested 2e5 deep" "$REC" "$T/deep_new" "$VP" sweep --merge "$T/deep_new" --out "$T/deep_merged"
[ -e "$T/deep_merged" ] && fail "failed merge created --out"

# --- 3. merge validates every field; a refused merge writes nothing
# Copies of shard 2 whose first point record (or header line) is changed, all
# made by one python run: NAME<TAB>CODE per line (CODE sees r, hdr, lines).
make_mutants() {
    python3 - "$T" "$T/s2" "$REC" <<'EOF'
import json, os, shutil, sys
root, src, rec = sys.argv[1], sys.argv[2], sys.argv[3]
specs = {
    "idx_huge": 'r["index"] = 1e20',
    "idx_range": 'r["index"] = 4',
    "idx_neg": 'r["index"] = -1',
    "pt_value": 'r["point"]["sgm.blocks"] = "7"',
    "pt_key": 'r["point"]["sgm.nosuch"] = "1"',
    "val_type": 'r["values"]["fps"] = "fast"',
    "feas_type": 'r["feasible"] = "yes"',
    "cap_type": 'r["bram36_capacity"] = "lots"',
    "cfg_key": 'r["config"]["no.such"] = "1"',
    "grid_empty": 'hdr["sweep"]["grid"] = []; lines[0] = json.dumps(hdr)',
    "grid_values": 'hdr["sweep"]["grid"][0]["values"] = []; lines[0] = json.dumps(hdr)',
    "grid_key": 'hdr["sweep"]["grid"][0]["key"] = "sgm.nosuch"; lines[0] = json.dumps(hdr)',
    "points": 'hdr["sweep"]["points"] = 1e20; lines[0] = json.dumps(hdr)',
    "notjson": 'lines[1] = "{not json"',
}
for name, code in specs.items():
    d = os.path.join(root, name)
    shutil.rmtree(d, ignore_errors=True)
    shutil.copytree(src, d)
    path = os.path.join(d, rec)
    lines = open(path).read().splitlines()
    hdr = json.loads(lines[0])
    r = json.loads(lines[1])
    before = list(lines)
    exec(code)
    if lines == before:  # the code changed the record, not the lines
        lines[1] = json.dumps(r)
    open(path, "w").write("\n".join(lines) + "\n")
EOF
}
make_mutants
refuse "merge with index 1e20" "index" "$T/s1" "$VP" sweep --merge "$T/s1" "$T/idx_huge" --out "$T/m"
refuse "merge with index out of range" "index" "$T/s1" "$VP" sweep --merge "$T/s1" "$T/idx_range" --out "$T/m"
refuse "merge with a negative index" "index" "$T/s1" "$VP" sweep --merge "$T/s1" "$T/idx_neg" --out "$T/m"
refuse "merge with a point value not of its index" "sgm.blocks" "$T/s1" "$VP" sweep --merge "$T/s1" "$T/pt_value" --out "$T/m"
refuse "merge with an unknown key in a point" "sgm.nosuch" "$T/s1" "$VP" sweep --merge "$T/s1" "$T/pt_key" --out "$T/m"
refuse "merge with a text fps" "fps" "$T/s1" "$VP" sweep --merge "$T/s1" "$T/val_type" --out "$T/m"
refuse "merge with feasible not true/false" "feasible" "$T/s1" "$VP" sweep --merge "$T/s1" "$T/feas_type" --out "$T/m"
refuse "merge with a text BRAM capacity" "bram36_capacity" "$T/s1" "$VP" sweep --merge "$T/s1" "$T/cap_type" --out "$T/m"
refuse "merge with an unknown config key" "no.such" "$T/s1" "$VP" sweep --merge "$T/s1" "$T/cfg_key" --out "$T/m"
# the sweep definition in the header line
refuse "merge with an empty grid" "grid" "$T/s1" "$VP" sweep --merge "$T/grid_empty" --out "$T/m"
refuse "merge with a grid key without values" "grid" "$T/s1" "$VP" sweep --merge "$T/grid_values" --out "$T/m"
refuse "merge with an unknown grid key" "sgm.nosuch" "$T/s1" "$VP" sweep --merge "$T/grid_key" --out "$T/m"
refuse "merge with points 1e20" "points" "$T/s1" "$VP" sweep --merge "$T/points" --out "$T/m"
refuse "merge with a line that is not JSON" "$REC" "$T/s1" "$VP" sweep --merge "$T/s1" "$T/notjson" --out "$T/m"
[ -e "$T/m" ] && fail "a refused merge created --out"
# a legacy sweep.json (before sweep.jsonl) whose row would break the plots after the CSV (was: CSV written, exit 1)
rm -rf "$T/legacy" && mkdir "$T/legacy" && python3 - "$T/legacy/sweep.json" <<'EOF'
import json, sys
g = [{"key": "sgm.blocks", "values": ["1"]}]
d = {"platform": "", "sets": [], "frames": 1, "grid": g, "points": 1}
row = {"index": 0, "point": {"sgm.blocks": "1"}, "values": {"fps": 1.0}, "feasible": True, "reason": "",
       "simulated": True, "device": "xc7z020", "bram36_capacity": "lots", "wall_s": 1.0, "config": {"sgm.blocks": "1"}}
json.dump({"sweep": d, "shard": "", "columns": [], "rows": [row]}, open(sys.argv[1], "w"))
EOF
refuse "merge of a legacy sweep.json with a bad field" "bram36_capacity" "$T/legacy" "$VP" sweep --merge "$T/legacy" --out "$T/m"
[ -e "$T/m" ] && fail "a refused merge created --out"
# a good merge into an existing folder replaces nothing when it fails
mkdir -p "$T/existing" && echo keep > "$T/existing/note.txt"
refuse "merge into an existing folder, refused" "index" "$T/existing" "$VP" sweep --merge "$T/s1" "$T/idx_huge" --out "$T/existing"
"$VP" sweep --merge "$T/s2" "$T/s1" --out "$T/merged" 2> "$T/merge.log" || { cat "$T/merge.log"; fail "good merge failed"; }
cmp -s "$T/ref/sweep.csv" "$T/merged/sweep.csv" || fail "merged shards differ from the whole sweep"
ok "merge validates every field and writes nothing on failure"

# --- 4. resume retries a point whose child crashed; an infeasible point is not retried
rm -rf "$T/crash"
# points long enough (~1-2 s each) that the child seen below is still running when it is
# killed: with 1 frame a point ended in ~0.1 s and the kill could land after it (a flaky test)
CRASH=(--set image.width=320 --set image.height=240 --frames 300 --jobs 2)
"$VP" sweep "${CRASH[@]}" --grid sgm.blocks=1,2,3 --out "$T/crash" > /dev/null 2> "$T/crash.log" &
SWEEP_PID=$!
# kill the first child we see
while kill -0 "$SWEEP_PID" 2> /dev/null; do  # (no time cap: a loaded machine may take long, issue 21)
    CH=$(pgrep -P "$SWEEP_PID" | head -1)
    [ -n "$CH" ] && break
    sleep 0.05
done
[ -n "$CH" ] || fail "no child process of the sweep seen"
kill -9 "$CH"
wait "$SWEEP_PID"
SWEEP_PID=
grep -q 'crashed (signal 9)' "$T/crash.log" || fail "killed child not reported as crashed: $(cat "$T/crash.log")"
"$VP" sweep "${CRASH[@]}" --grid sgm.blocks=1,2,3 --out "$T/crash" 2> "$T/crash2.log" || fail "resume after a crash failed"
grep -q 'skipped 2 of 3 points' "$T/crash2.log" || fail "resume should skip the 2 good points and rerun the crashed one: $(cat "$T/crash2.log")"
[ "$(grep -c '^\[' "$T/crash2.log")" -eq 1 ] || fail "resume should run exactly the crashed point: $(cat "$T/crash2.log")"
grep -q 'crashed' "$T/crash/sweep.csv" && fail "the retried point is still recorded as crashed: $(cat "$T/crash/sweep.csv")"
ok "a crashed point is retried on resume"
# infeasible (does not fit the device) is a result, not a failure
rm -rf "$T/inf"
"$VP" sweep --frames 1 --jobs 2 --grid sgm.blocks=7 --out "$T/inf" 2> /dev/null || fail "infeasible sweep failed"
"$VP" sweep --frames 1 --jobs 2 --grid sgm.blocks=7 --out "$T/inf" 2> "$T/inf2.log" || fail "infeasible resume failed"
grep -q 'skipped 1 of 1 points' "$T/inf2.log" || fail "an infeasible point must not be retried: $(cat "$T/inf2.log")"
ok "an infeasible point is kept, not retried"

# --- 5. SIGINT / SIGTERM to the sweep parent alone
# sig SIGNAL CODE: interrupt a 6-point sweep into a folder holding a finished
# sweep; children stopped, no temporary files, folder as before or only
# complete records added, exit 128+n; a rerun gives the uninterrupted CSV
G6=(--grid sgm.blocks=1,2,3 --grid pl.clock_mhz=100,150)
FULL=(--set image.width=320 --set image.height=240 --frames 60 --jobs 2)  # long enough a point (~0.3 s) to be interrupted
"$VP" sweep "${FULL[@]}" "${G6[@]}" --out "$T/whole6" 2> /dev/null || fail "6-point sweep failed"
sig() {
    local s=$1 code=$2 d="$T/int_$1"
    rm -rf "$d"
    "$VP" sweep "${FULL[@]}" --grid sgm.blocks=1 --out "$d" 2> /dev/null || fail "first sweep failed"
    cp "$d/sweep.csv" "$T/int.csv.before"
    # its own TMPDIR: what it leaves there is its own (counting /tmp/svp-sweep-* saw the
    # temporary files of sweeps other tests ran at the same time: a false failure under TSan)
    local tmpd="$T/tmp_$s"
    rm -rf "$tmpd" && mkdir -p "$tmpd"
    # (a background job of a script starts with SIGINT ignored: give it the default back)
    env --default-signal=INT TMPDIR="$tmpd" "$VP" sweep "${FULL[@]}" "${G6[@]}" --out "$d" > /dev/null 2> "$T/int.log" &
    SWEEP_PID=$!
    local kids=
    # until its children run, however long a loaded machine takes to get there (no
    # time cap: a 400 x 25 ms one failed under load, issue 21; CTest's timeout bounds it)
    while kill -0 "$SWEEP_PID" 2> /dev/null; do
        kids=$(pgrep -P "$SWEEP_PID" | tr '\n' ' ')
        [ -n "$kids" ] && break
        sleep 0.025
    done
    [ -n "$kids" ] || fail "$s: the sweep ended before a child was seen"
    kill -"$s" "$SWEEP_PID"
    wait "$SWEEP_PID"
    local rc=$?
    SWEEP_PID=
    [ $rc -eq "$code" ] || fail "$s: exit $rc, expected $code ($(cat "$T/int.log"))"
    for k in $kids; do
        kill -0 "$k" 2> /dev/null && fail "$s: child $k still running after the sweep stopped"
    done
    [ -z "$(ls -A "$tmpd")" ] || fail "$s: temporary files left behind in its TMPDIR: $(ls -A "$tmpd" | head -5 | tr '\n' ' ')"
    leftovers "$d" && fail "$s: temporary files left in $d: $(leftovers "$d")"
    cmp -s "$d/sweep.csv" "$T/int.csv.before" || fail "$s: sweep.csv changed by the interrupted sweep"
    python3 - "$d/$REC" <<'EOF' || fail "$s: $REC holds an incomplete record"
import json, sys
data = open(sys.argv[1]).read()
assert data.endswith("\n")
for l in data.splitlines():
    json.loads(l)
EOF
    "$VP" sweep "${FULL[@]}" "${G6[@]}" --out "$d" 2> "$T/int2.log" || fail "$s: resume failed: $(cat "$T/int2.log")"
    cmp -s "$d/sweep.csv" "$T/whole6/sweep.csv" || fail "$s: resumed sweep differs from the uninterrupted one:
$(diff "$d/sweep.csv" "$T/whole6/sweep.csv")"
    ok "$s: children stopped, nothing left behind, exit $rc, resume gives the uninterrupted CSV"
}
sig INT 130
sig TERM 143

# --- 6. a write that fails (file size limit: EFBIG, as a full disk gives ENOSPC)
rm -rf "$T/full"
"$VP" sweep "${SMALL[@]}" --grid sgm.blocks=1 --out "$T/full" 2> /dev/null || fail "small sweep failed"
before=$(snapshot "$T/full")
# room for one child's result, not for several records
(trap "" XFSZ; ulimit -f 48; exec "$VP" sweep "${SMALL[@]:0:6}" --grid sgm.blocks=1,2,3,4,5,6 --jobs 1 --out "$T/full") > /dev/null 2> "$T/full.err"
rc=$?
[ $rc -ne 0 ] || fail "a failed write was not reported (exit 0)"
[ $rc -lt 128 ] || fail "a failed write ended in a signal ($rc)"
[ "$(wc -l < "$T/full.err")" -le 7 ] || fail "too much on stderr: $(cat "$T/full.err")"
tail -1 "$T/full.err" | grep -q "$T/full" || fail "the error does not name the file: $(cat "$T/full.err")"
leftovers "$T/full" && fail "temporary files left after the failed write: $(leftovers "$T/full")"
python3 - "$T/full/$REC" <<'EOF' || fail "$REC holds an incomplete record after the failed write"
import json, sys
data = open(sys.argv[1]).read()
assert data.endswith("\n")
for l in data.splitlines():
    json.loads(l)
EOF
[ "$(snapshot "$T/full" | grep -v "$REC")" = "$(echo "$before" | grep -v "$REC")" ] || fail "files other than $REC changed by the failed sweep"
ok "write failure: $(tail -1 "$T/full.err")"
echo "all sweep hardening tests passed"
