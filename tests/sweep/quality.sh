#!/usr/bin/env bash
# --quality (issue 13): a point's quality columns are what `stereo-vp eval`
# says of the same disparity; the golden model runs once per distinct
# arithmetic (a timing-only axis scores nothing more, a resumed sweep reuses
# DIR/quality.jsonl); a folder set, the Middlebury set against `accuracy`'s own
# scoring, and the refusals.
set -uo pipefail
VP=$1
SHARED=${SVP_SHARED_DIR:-}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$T" || exit 1
S=(--set image.width=320 --set image.height=240 --set camera.mode=rectified)
near() {  # A B: equal to the 4 decimals eval prints
    python3 -c 'import sys; a,b=float(sys.argv[1]),float(sys.argv[2]); sys.exit(0 if abs(a-b)<=6e-5*max(1,abs(b)) else 1)' "$1" "$2"
}
# --- run --quality builtin against eval of the run's own disparity and ground truth
"$VP" run "${S[@]}" --set sgm.p2=48 --frames 1 --quality builtin --json --out r > r.json 2> r.err || fail "run --quality: $(cat r.err)"
D=$(python3 -c 'import json; print(json.load(open("r.json"))["config"]["sgm.disparities"])')
"$VP" eval --disparity r/disparity_0000.png --gt r/builtin_gt_x256.png --gt-scale 256 --x-min "$D" --valid-only --json > e.json ||
    fail "eval failed"
read -r q_rmse q_b1 q_b5 q_inv <<< "$(python3 -c 'import json; q=json.load(open("r.json"))["quality"]; print(q["rmse"],q["bad1"],q["bad5"],q["invalid_pct"])')"
read -r e_rmse e_b1 e_b5 e_inv <<< "$(python3 -c 'import json; e=json.load(open("e.json")); print(e["rmse"],e["bad_1_pct"],e["bad_5_pct"],100*e["invalid"]/e["pixels"])')"
near "$q_rmse" "$e_rmse" && near "$q_b1" "$e_b1" && near "$q_b5" "$e_b5" && near "$q_inv" "$e_inv" ||
    fail "run --quality ($q_rmse $q_b1 $q_b5 $q_inv) differs from eval ($e_rmse $e_b1 $e_b5 $e_inv)"
echo "ok: run --quality builtin = eval --valid-only --x-min D of the run's disparity (rmse $q_rmse, bad-5 $q_b5 %)"

# --- sweep --quality: columns = eval of `match` with the point's keys; once per arithmetic
G=(--grid sgm.p2=48,96 --grid pl.clock_mhz=100,150)
"$VP" sweep "${S[@]}" --frames 1 "${G[@]}" --quality builtin --out s 2> s.err || fail "sweep --quality: $(tail -2 s.err)"
grep -q "quality on builtin: 2 distinct arithmetic(s), 2 scored" s.err || fail "expected 2 arithmetics for 4 points: $(grep quality s.err)"
python3 - s/sweep.csv > cols.txt << 'PY' || fail "sweep.csv quality columns: $(head -2 s/sweep.csv)"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 4
for r in rows:
    for c in ("quality.rmse", "quality.bad1", "quality.bad5", "quality.invalid_pct"):
        float(r[c])
by = {}
for r in rows:
    by.setdefault(r["sgm.p2"], set()).add((r["quality.rmse"], r["quality.bad5"]))
assert all(len(v) == 1 for v in by.values()), by          # a timing key changes nothing
assert by["48"] != by["96"], by                            # an arithmetic key does
r = [r for r in rows if r["sgm.p2"] == "96"][0]
print(r["quality.rmse"], r["quality.bad1"], r["quality.bad5"])
PY
read -r c_rmse c_b1 c_b5 < cols.txt
"$VP" match --left r/camera_left_0000.png --right r/camera_right_0000.png --set sgm.p2=96 --out m96.png > /dev/null || fail "match"
"$VP" eval --disparity m96.png --gt r/builtin_gt_x256.png --gt-scale 256 --x-min "$D" --valid-only --json > e96.json || fail "eval"
read -r e_rmse e_b1 e_b5 <<< "$(python3 -c 'import json; e=json.load(open("e96.json")); print(e["rmse"],e["bad_1_pct"],e["bad_5_pct"])')"
near "$c_rmse" "$e_rmse" && near "$c_b1" "$e_b1" && near "$c_b5" "$e_b5" ||
    fail "sweep's quality of sgm.p2=96 ($c_rmse $c_b1 $c_b5) differs from eval of match ($e_rmse $e_b1 $e_b5)"
echo "ok: sweep --quality columns = eval of match with the point's keys; 2 golden runs for 4 points"
# a timing-only value added: its points reuse the cached scores
"$VP" sweep "${S[@]}" --frames 1 --grid sgm.p2=48,96 --grid pl.clock_mhz=100,150,200 --quality builtin --out s 2> s2.err ||
    fail "extended sweep: $(tail -2 s2.err)"
grep -q "2 distinct arithmetic(s), 0 scored in [0-9.]* s, 2 from quality.jsonl" s2.err || fail "the cache was not used: $(grep quality s2.err)"
[ "$(wc -l < s/sweep.csv)" -eq 7 ] || fail "extended sweep: expected 6 points"
echo "ok: a resumed sweep with a timing-only value added scores nothing again (quality.jsonl)"

# --- a folder set: the same pair as NAME_left/right/gt.png gives the builtin's figures
mkdir set
cp r/camera_left_0000.png set/a_left.png && cp r/camera_right_0000.png set/a_right.png && cp r/builtin_gt_x256.png set/a_gt.png
"$VP" run "${S[@]}" --set sgm.p2=48 --frames 1 --quality set --quality-gt-scale 256 --json > f.json 2> f.err || fail "folder set: $(cat f.err)"
f_rmse=$(python3 -c 'import json; print(json.load(open("f.json"))["quality"]["rmse"])')
[ "$f_rmse" = "$q_rmse" ] || fail "folder set rmse $f_rmse != builtin's $q_rmse"
echo "ok: a folder of NAME_left/right/gt.png"

# --- Middlebury, against `accuracy`'s own scoring of the board profile under this protocol
if [ -n "$SHARED" ] && [ -d "$SHARED/reference/middlebury" ]; then
    "$VP" run --profile board --frames 1 --quality middlebury --shared "$SHARED" --json > mb.json 2> mb.err || fail "middlebury: $(cat mb.err)"
    "$VP" accuracy --shared "$SHARED" --json > acc.json 2> /dev/null || fail "accuracy failed"
    python3 - << 'PY' || fail "middlebury quality differs from accuracy's golden --profile board figures"
import json
q = {p["name"]: p for p in json.load(open("mb.json"))["quality"]["pairs"]}
a = json.load(open("acc.json"))
assert a["quality_protocol"]["name"] == "x>=D, valid only, all known gt, gt x640/w", a["quality_protocol"]
for s in a["scenes"]:
    m, p = s["quality_protocol_board"], q[s["scene"]]
    for k, kk in (("rmse", "rmse"), ("bad5", "bad5_pct"), ("bad1", "bad1_pct")):
        assert abs(p[k] - m[kk]) < 1e-9, (s["scene"], k, p[k], m[kk])
print("ok: middlebury quality = accuracy's figures per scene")
PY
else
    echo "note: $SHARED/reference absent: the Middlebury set is not checked here"
fi

# --- refusals: one line, exit 2, nothing written
refuse() {
    local want=$1
    shift
    "$VP" "$@" > x.out 2> x.err
    local rc=$?
    [ $rc -eq 2 ] && [ "$(wc -l < x.err)" -eq 1 ] && grep -q -- "$want" x.err || fail "$* : expected '$want', exit 2 (got $rc: $(cat x.err))"
}
mkdir empty nogt
cp set/a_left.png set/a_right.png nogt/
refuse "no NAME_left.png" run --frames 1 --quality empty --out o1
refuse "has no ground truth a_gt.png" run --frames 1 --quality nogt --out o1
refuse "not builtin, middlebury or a folder" run --frames 1 --quality nosuch --out o1
refuse "must be a positive number" run --frames 1 --quality set --quality-gt-scale 0 --out o1
refuse "reference/middlebury is missing" run --frames 1 --quality middlebury --shared "$T/none" --out o1
refuse "has no ground truth a_gt.png" sweep --frames 1 --grid sgm.p2=48,96 --quality nogt --out o1
[ ! -e o1 ] || fail "a refused --quality left o1 behind"
echo "ok: refusals"
