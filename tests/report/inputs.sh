#!/usr/bin/env bash
# `stereo-vp report` on bad folders: one line on stderr, exit 2, no page (and an
# earlier page left as it was: the write is atomic); text from the files is
# escaped and SVG from the folder is inlined without its scripts, handlers and
# external links; an explore-like sweep.json (quality.* columns, a front
# marker, extra columns) and a CSV-only folder are read.
#   inputs.sh STEREO_VP
set -u
SVP="$1"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0

# refused DESCRIPTION WANT_IN_MESSAGE ARGS...: exit 2, one line naming the problem, nothing written
refused() {
    local what=$1 want=$2
    shift 2
    local before
    before=$(find "$T" -mindepth 1 -newer "$T/stamp" 2>/dev/null | sort)
    "$SVP" report "$@" >"$T/stdout" 2>"$T/stderr"
    local rc=$?
    local after
    after=$(find "$T" -mindepth 1 -newer "$T/stamp" 2>/dev/null | grep -v -E '/(stdout|stderr)$' | sort)
    if [ $rc -ne 2 ] || [ "$(wc -l <"$T/stderr")" -ne 1 ] || ! grep -q '^stereo-vp: error: ' "$T/stderr" ||
       ! grep -q -F -- "$want" "$T/stderr" || [ -s "$T/stdout" ]; then
        echo "FAIL: $what: rc=$rc stderr=$(head -c 300 "$T/stderr")"; fail=1
    elif [ "$after" != "$(echo "$before" | grep -v -E '/(stdout|stderr)$')" ]; then
        echo "FAIL: $what: wrote $after"; fail=1
    else
        echo "ok   $what: $(cat "$T/stderr")"
    fi
}

"$SVP" run --frames 1 --out "$T/run" -q >/dev/null 2>&1 || { echo "FAIL: run"; exit 1; }
"$SVP" sweep --grid sgm.blocks=1,2 --frames 1 --jobs 2 --out "$T/sweep" >/dev/null 2>&1 || { echo "FAIL: sweep"; exit 1; }
mkdir -p "$T/empty" "$T/other"
echo hello >"$T/other/notes.txt"
echo x >"$T/file"
cp -r "$T/run" "$T/torn"
head -c 4000 "$T/run/report.json" >"$T/torn/report.json"
echo "<p>earlier page</p>" >"$T/torn/report.html"
cp -r "$T/run" "$T/emptyjson" && : >"$T/emptyjson/report.json"
cp -r "$T/run" "$T/notrun" && echo '{"hello": 1}' >"$T/notrun/report.json"
cp -r "$T/run" "$T/deep" && python3 -c "print('['*100000 + ']'*100000)" >"$T/deep/report.json"
cp -r "$T/sweep" "$T/tornsweep" && head -c 300 "$T/sweep/sweep.json" >"$T/tornsweep/sweep.json"
cp -r "$T/sweep" "$T/norows" && echo '{"sweep": {}}' >"$T/norows/sweep.json"
mkdir -p "$T/csvbad" && printf 'sgm.blocks,fps,feasible\n1,"2.1,true\n' >"$T/csvbad/sweep.csv"
mkdir -p "$T/both" && cp "$T/run/report.json" "$T/sweep/sweep.json" "$T/both/"
# issue 21: figures that are not figures (rendered without a note before), CSV text after a closing quote
for c in fps=abc bram36=-5; do
    cp -r "$T/run" "$T/fig-$c"
    python3 -c '
import json, sys
p, c = sys.argv[1], sys.argv[2]
j = json.load(open(p))
if c == "fps=abc": j["fps"] = "abc"
else: j["resources"]["bram36"] = -5
json.dump(j, open(p, "w"))' "$T/fig-$c/report.json" "$c"
done
mkdir -p "$T/csvafter" && printf 'sgm.blocks,fps,feasible\n1,"2.1"x,true\n2,"3.5,true\n4,5.5,true\n' >"$T/csvafter/sweep.csv"
sleep 1
touch "$T/stamp"
sleep 1

refused "missing folder" "no such folder" "$T/nothere"
refused "a file, not a folder" "not a folder" "$T/file"
refused "empty folder" "neither a run folder" "$T/empty"
refused "folder of other files" "neither a run folder" "$T/other"
refused "torn report.json (earlier page kept)" "report.json: not valid JSON" "$T/torn"
refused "empty report.json" "report.json: is empty" "$T/emptyjson"
refused "report.json of something else" "not a run's report" "$T/notrun"
refused "report.json nested 100000 deep" "nested more than" "$T/deep"
refused "torn sweep.json" "sweep.json: not valid JSON" "$T/tornsweep"
refused "sweep.json without rows" "no \"rows\" array" "$T/norows"
refused "sweep.csv with an open quote" "not closed" "$T/csvbad"
refused "run and sweep files together" "holds both" "$T/both"
refused "report.json fps \"abc\"" 'report.json: fps = "abc" is not a number' "$T/fig-fps=abc"
refused "report.json bram36 -5" "report.json: resources.bram36 = -5 is out of range" "$T/fig-bram36=-5"
refused "sweep.csv text after a closing quote" "sweep.csv: line 2: text after a quoted field's closing quote" "$T/csvafter"
refused "--out is a folder" "is a folder" "$T/run" --out "$T/empty"
refused "no folder given" "DIR is required" 
if [ "$(cat "$T/torn/report.html")" != "<p>earlier page</p>" ]; then echo "FAIL: the earlier page of a torn folder was changed"; fail=1; fi
if ls -a "$T"/* | grep -q -E '\.tmp|partial'; then echo "FAIL: temporary files left: $(ls -a "$T"/* | grep -E '\.tmp|partial')"; fail=1; fi

# ---- hostile text and SVG are escaped / cleaned
mkdir -p "$T/hostile"
python3 - "$T/sweep/sweep.json" "$T/hostile" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
out = sys.argv[2]
k = 'sgm.blocks<script>alert(1)</script>'
j["sweep"]["grid"][0]["key"] = k
for r in j["rows"]:
    r["point"] = {k: '"><img src=x onerror=alert(2)>'}
    r["reason"] = "<b>bold & </table>"
    r["values"]["quality.bad5"] = 12.5 - r["index"]
    r["values"]["quality.rmse"] = 3.25
    r["values"]["front"] = r["index"] == 1
    r["rank"] = r["index"] + 1          # an extra scalar an explore may add
j["columns"] += ["quality.bad5", "quality.rmse", "front"]
json.dump(j, open(out + "/sweep.json", "w"))
open(out + "/evil.svg", "w").write(
    '<?xml version="1.0"?>\n<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" '
    'width="100" height="50" onload="alert(3)"><script>alert(4)</script><style>body{display:none}</style>'
    '<defs><path id="p" d="M0,0 h10"/></defs><use xlink:href="#p"/><use xlink:href="https://evil.example/x.svg#a"/>'
    '<a href="javascript:alert(5)"><text x="5" y="20">plot &amp; &lt;text&gt;</text></a>'
    '<rect width="10" height="10" fill="url(https://evil.example/f)"/><rect width="10" height="10" fill="url(#p)"/>'
    '<foreignObject><div xmlns="http://www.w3.org/1999/xhtml">html</div></foreignObject></svg>\n')
open(out + "/broken.svg", "w").write('<svg xmlns="http://www.w3.org/2000/svg"><g></svg>')
open(out + "/bomb.svg", "w").write('<!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa">]><svg xmlns="http://www.w3.org/2000/svg">&a;</svg>')
open(out + "/bad.png", "wb").write(b"\x89PNG\r\n\x1a\n" + b"\0" * 20)
EOF
if ! "$SVP" report "$T/hostile" --json >"$T/h.json" 2>"$T/h.err"; then
    echo "FAIL: hostile sweep folder: $(cat "$T/h.err")"; fail=1
else
    page="$T/hostile/report.html"
    for bad in '<script' 'onload' 'javascript:' 'evil.example' '<style>body' '<foreignObject' 'xmlns' '<b>bold' '<img src=x'; do
        if grep -q -F -- "$bad" "$page"; then echo "FAIL: hostile: the page holds $bad"; fail=1; fi
    done
    for good in 'sgm.blocks&lt;script&gt;alert(1)&lt;/script&gt;' '&quot;&gt;&lt;img src=x onerror=alert(2)&gt;' '&lt;b&gt;bold &amp; &lt;/table&gt;' \
                'plot &amp; &lt;text&gt;' 'id="s1-p"' 'href="#s1-p"' 'fill="url(#s1-p)"' 'fps vs quality (bad 5)' 'quality.rmse' \
                '>front (file)<' '<th class="n">rank</th>' 'broken.svg: not valid XML' 'bomb.svg: has an ENTITY declaration' \
                'bad.png: not a readable image'; do
        grep -q -F -- "$good" "$page" || { echo "FAIL: hostile: the page lacks $good"; fail=1; }
    done
    python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert 'fps vs quality (bad 5)' in j['charts'] and 'evil.svg' in j['plots'] and len(j['notes'])==3, j" "$T/h.json" ||
        { echo "FAIL: hostile: --json"; fail=1; }
    [ $fail -eq 0 ] && echo "ok   hostile keys, values and SVG escaped or dropped; quality, front and extra columns shown"
fi

# ---- a folder with only sweep.csv (explore-like: a front column and quality values)
mkdir -p "$T/csv"
printf 'sgm.blocks,pl.clock_mhz,fps,resources.bram36,power_w.total,quality.bad5,front,feasible,reason\n1,100,2.17,31.5,1.96,20.5,false,true,\n5,100,10.2,131.5,2.37,9.5,true,true,\n8,100,15.1,205,2.9,9.5,false,false,"BRAM36 205 > 140, LUT"\n' >"$T/csv/sweep.csv"
if "$SVP" report "$T/csv" --out "$T/csv.html" >/dev/null 2>"$T/c.err" && grep -q 'BRAM36 205 &gt; 140, LUT' "$T/csv.html" &&
   grep -q 'fps vs quality (bad 5)' "$T/csv.html" && grep -q '<tr class="front">' "$T/csv.html" && grep -q '<tr class="bad">' "$T/csv.html" &&
   grep -q 'href="csv/sweep.csv"' "$T/csv.html"; then
    echo "ok   sweep.csv alone (front marker, quality, infeasible row, --out elsewhere with a relative link)"
else
    echo "FAIL: sweep.csv alone: $(cat "$T/c.err")"; fail=1
fi
# report A --compare B (issue 24): the figures side by side; --json one document whose values are the two
# report.json's and whose deltas are B - A; a page only with --out; a sweep folder or a missing one refused
"$SVP" run --frames 1 --set sgm.blocks=2 --out "$T/run2" -q >/dev/null 2>&1 || { echo "FAIL: run2"; exit 1; }
rm -f "$T/run/report.html" "$T/run2/report.html"
if "$SVP" report "$T/run" --compare "$T/run2" >"$T/cmp.txt" 2>"$T/cmp.err" && grep -q '^  fps (fps) ' "$T/cmp.txt" &&
   grep -q '^busy per block$' "$T/cmp.txt" && grep -q '^  B: ' "$T/cmp.txt" && [ ! -s "$T/cmp.err" ] &&
   [ ! -e "$T/run/report.html" ] && [ ! -e "$T/run2/report.html" ]; then
    echo "ok   report --compare: a table, no page written"
else
    echo "FAIL: report --compare: $(head -c 300 "$T/cmp.err") $(head -5 "$T/cmp.txt")"; fail=1
fi
"$SVP" report "$T/run" --compare "$T/run2" --json >"$T/cmp.json" 2>"$T/cmp.err"
if /usr/bin/python3 - "$T/cmp.json" "$T/run/report.json" "$T/run2/report.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))          # one document: json.load refuses anything after it
a, b = json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
rows = {(r["group"], r["name"]): r for r in d["rows"]}
def check(key, va, vb):
    r = rows[key]
    assert abs(r["a"] - va) < 1e-9 and abs(r["b"] - vb) < 1e-9, (key, r, va, vb)
    assert abs(r["delta"] - (vb - va)) < 1e-9, (key, r)
    if va: assert abs(r["delta_pct"] - 100 * (vb - va) / abs(va)) < 1e-6, (key, r)
check(("throughput", "fps"), a["fps"], b["fps"])
check(("power", "total"), a["power_w"]["total"], b["power_w"]["total"])
check(("resources", "BRAM36"), a["resources"]["bram36"], b["resources"]["bram36"])
check(("latency", "mean"), a["latency_ms"]["mean"], b["latency_ms"]["mean"])
names_a = {x["name"] for x in a["blocks"]}
names_b = {x["name"] for x in b["blocks"]}
assert names_a != names_b, "the two runs should have different blocks"
for n in names_a | names_b:
    r = rows[("busy per block", n)]
    assert (r["a"] is None) == (n not in names_a) and (r["b"] is None) == (n not in names_b), r
    if r["a"] is None or r["b"] is None: assert r["delta"] is None, r
for p in a["ports"]:
    assert ("busy per port", p["name"]) in rows, p["name"]
assert d["limited_by"]["a"] and d["limited_by"]["b"], d["limited_by"]
assert "out" not in d, d
PY
then echo "ok   report --compare --json: one document, values and deltas from the two reports"
else echo "FAIL: report --compare --json: $(head -c 300 "$T/cmp.err")"; fail=1
fi
if "$SVP" report "$T/run" --compare "$T/run2" --out "$T/cmp.html" --json >"$T/cmp2.json" 2>"$T/cmp.err" &&
   /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["out"].endswith("cmp.html")' "$T/cmp2.json" &&
   grep -q '<h2>Side by side</h2>' "$T/cmp.html" && grep -q '<th colspan="5">busy per port</th>' "$T/cmp.html"; then
    echo "ok   report --compare --out: the page"
else
    echo "FAIL: report --compare --out: $(head -c 300 "$T/cmp.err")"; fail=1
fi
touch "$T/stamp"
refused "compare with a sweep folder" "not a run folder (no report.json)" "$T/run" --compare "$T/sweep"
refused "compare with a missing folder" "nosuch: no such folder" "$T/run" --compare "$T/nosuch"
refused "compare from a sweep folder" "not a run folder" "$T/sweep" --compare "$T/run" --out "$T/c3.html"
refused "compare with an empty name" "the second folder is empty" "$T/run" --compare ""
exit $fail
