#!/usr/bin/env bash
# Read-after-write hazards between blocks (issue 20). The default run has none:
# no hazard entries, no recompute, no hazard warning. firmware.buffering=shared
# starts the SGM blocks together with the remaps on the buffer they write:
# every block reports the remaps' writes to its input rows (one warning line
# per block), recomputes from the rows as read, and two runs agree exactly.
set -uo pipefail
VP=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$T" || exit 1

"$VP" run --frames 2 --out d > d.out 2> d.err || fail "default run: $(tail -3 d.err)"
grep -q "svp/hazard\|read-after-write" d.err && fail "default run warns of hazards: $(cat d.err)"
python3 - d/report.json <<'EOF' || fail "default run report"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["hazards"] == [] and r["hazards_dropped"] == 0, r["hazards"][:3]
for b in r["blocks"]:
    assert b["input_races"] == 0, b
    assert b.get("recomputes", 0) == 0, b
EOF

for run in s1 s2; do
    "$VP" run --set firmware.buffering=shared --frames 2 --out $run > $run.out 2> $run.err || fail "shared run: $(tail -3 $run.err)"
done
n=$(grep -c "read-after-write hazard" s1.err)
[ "$n" = 5 ] || fail "expected one hazard warning per SGM block (5), got $n: $(cat s1.err)"
for k in 0 1 2 3 4; do
    grep -q "warning: soc.SGM_GreyCost_$k: .* read-after-write hazards in 2 frames (0-1).* recomputes\? from the rows as read" s1.err ||
        fail "no summary line for SGM_GreyCost_$k: $(cat s1.err)"
done
grep -q "buffer race" s1.err && fail "the old buffer race warning is still there"
python3 - s1/report.json s2/report.json <<'EOF' || fail "shared run report"
import json, sys
a = json.load(open(sys.argv[1]))
b = json.load(open(sys.argv[2]))
hz = a["hazards"]
assert hz, "no hazards"
assert hz == b["hazards"], "two runs report different hazards"
assert a["hazards_dropped"] == 0
# block k of 5 with the SPEC sections reads rows [96k - 3, 96k + 99) (r = 3) of 480
writer_of = {"rect_left[0]": "soc.remap_hls_0", "rect_right[0]": "soc.remap_hls_1"}
seen = set()
for h in hz:
    assert h["reader"].startswith("soc.SGM_GreyCost_"), h
    k = int(h["reader"][-1])
    assert h["buffer"] in writer_of and h["writer"] == writer_of[h["buffer"]], h
    lo, hi = max(0, 96 * k - 3), min(479, 96 * k + 98)
    assert lo <= h["rows"][0] <= h["rows"][1] <= hi, (h, lo, hi)
    assert h["frame"] in (0, 1) and h["frame"] == h["reader_run"], h
    assert h["order"] in ("read_before_write", "write_before_read"), h
    if h["order"] == "read_before_write":
        assert h["write_ms"][1] >= h["read_ms"][0], h
    seen.add((k, h["buffer"], h["frame"], h["order"]))
    assert h["bytes"] == (h["rows"][1] - h["rows"][0] + 1) * 640, h
for k in range(5):
    for buf in writer_of:
        for f in (0, 1):
            assert (k, buf, f, "write_before_read") in seen, (k, buf, f)
    if k > 0:  # the remaps reach block k's first rows only after it read them
        assert (k, "rect_left[0]", 0, "read_before_write") in seen, k
recomputes = [x["recomputes"] for x in a["blocks"] if "recomputes" in x]
assert len(recomputes) == 5 and all(n >= 1 for n in recomputes), recomputes
assert recomputes == [x["recomputes"] for x in b["blocks"] if "recomputes" in x]
def strip(r):
    r = dict(r)
    r.pop("sim")
    return r
assert strip(a) == strip(b), "two shared runs differ beyond the wall-clock figures"
EOF
for f in disparity_0000.png disparity_0001.png vga.png; do
    cmp -s s1/$f s2/$f || fail "two shared runs wrote different $f"
done
cmp -s s1/disparity_0000.png d/disparity_0000.png && fail "the shared run's first frame (rows read before the remaps wrote them) equals the double-buffered one"
echo "hazards: ok"
