#!/usr/bin/env bash
# Bad input to `stereo-vp match | remap | eval` (SPEC 12): each case must exit
# non-zero with exactly one line on stderr naming the problem, and leave no
# output file (nor a temporary) behind. Plus positive cases that succeed.
#
# usage: bash bad_input.sh /path/to/stereo-vp
# Test images are generated here: plain-text PGM (P2) from a fixed-seed
# Park-Miller generator in awk (exact in double arithmetic, so mawk and gawk
# agree), maps as hand-written OpenCV FileStorage YAML.
set -u
SVP=$(readlink -f "${1:?usage: bad_input.sh STEREO_VP}")
[ -x "$SVP" ] || { echo "not executable: $SVP"; exit 2; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 2
mkdir out

# pgm W H SEED SHIFT: noise texture; SHIFT > 0 gives right(x) = left(x + SHIFT).
pgm() {
    awk -v w="$1" -v h="$2" -v seed="$3" -v shift="$4" 'BEGIN {
        s = seed; pitch = w + 64
        for (i = 0; i < pitch * h; i++) { s = (s * 16807) % 2147483647; v[i] = s % 256 }
        printf "P2\n%d %d\n255\n", w, h
        for (y = 0; y < h; y++) {
            line = ""
            for (x = 0; x < w; x++) line = line " " v[y * pitch + x + shift]
            print line
        }
    }'
}
# map W H: map1 (CV_16SC2) = identity, map2 (CV_16UC1) = some fractions.
map() {
    awk -v w="$1" -v h="$2" 'BEGIN {
        printf "%%YAML:1.0\n---\nmap1: !!opencv-matrix\n   rows: %d\n   cols: %d\n   dt: \"2s\"\n   data: [", h, w
        sep = " "
        for (y = 0; y < h; y++) for (x = 0; x < w; x++) { printf "%s%d, %d", sep, x, y; sep = ", " }
        printf " ]\nmap2: !!opencv-matrix\n   rows: %d\n   cols: %d\n   dt: w\n   data: [", h, w
        sep = " "
        for (i = 0; i < w * h; i++) { printf "%s%d", sep, (i % 7) * 33; sep = ", " }
        printf " ]\n"
    }'
}

pgm 64 48 1 0 > left.pgm
pgm 64 48 1 4 > right.pgm     # the left texture shifted by 4 px
pgm 40 48 2 0 > narrow.pgm
echo "this is not an image" > junk.pgm
map 64 48 > map64.yml
map 32 24 > map32.yml

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_bad NAME KEYWORD OUTFILE ARGS...: KEYWORD (fixed string) must appear
# in the single stderr line; OUTFILE ("" for none) must not exist afterwards.
expect_bad() {
    local name=$1 keyword=$2 outfile=$3 before=$failures
    shift 3
    "$SVP" "$@" > stdout.txt 2> stderr.txt
    local rc=$? lines
    lines=$(awk 'END { print NR }' stderr.txt)
    local msg
    msg=$(head -c 300 stderr.txt | tr '\n' '|')
    [ "$rc" -ne 0 ] || fail "$name: exit status 0"
    [ "$lines" -eq 1 ] || fail "$name: $lines lines on stderr: $msg"
    grep -qiF -- "$keyword" stderr.txt || fail "$name: stderr does not name '$keyword': $msg"
    if [ -n "$outfile" ] && [ -e "$outfile" ]; then fail "$name: $outfile was written"; fi
    if [ -n "$(ls -A out)" ]; then fail "$name: left files in out/: $(ls -A out | tr '\n' ' ')"; fi
    rm -rf out && mkdir out
    [ "$failures" -ne "$before" ] || echo "ok   $name: rc $rc: $msg"
}

M="match --left left.pgm --right right.pgm --out out/d.png"
expect_bad "missing left image"      "nope.pgm"        out/d.png match --left nope.pgm --right right.pgm --out out/d.png
expect_bad "unreadable right image"  "junk.pgm"        out/d.png match --left left.pgm --right junk.pgm --out out/d.png
expect_bad "left/right sizes differ" "40x48"           out/d.png match --left left.pgm --right narrow.pgm --out out/d.png
expect_bad "D = 300"                 "sgm.disparities" out/d.png $M --set sgm.disparities=300
expect_bad "D = 100 > width 64"      "sgm.disparities" out/d.png $M --set sgm.disparities=100
expect_bad "D = 92 (default) > 64"   "sgm.disparities" out/d.png $M
expect_bad "even window 6"           "sgm.window"      out/d.png $M --set sgm.disparities=16 --set sgm.window=6
# the command line itself (issue 24): an unknown subcommand is named, with the list and a near one
expect_bad "unknown subcommand"      "no subcommand 'frobnicate'" "" frobnicate --out out/x
expect_bad "mistyped subcommand"     "did you mean 'run'?"        "" rnu --frames 1
# a mistyped key names the nearest one (issue 24); a key far from every key gets no guess
expect_bad "mistyped --set key"      "unknown key 'sgm.blcks' (did you mean 'sgm.blocks'?)" "" run --frames 1 --set sgm.blcks=2 --out out/k
expect_bad "mistyped --grid key"     "unknown key 'pl.clock_mz' (did you mean 'pl.clock_mhz'?)" "" sweep --grid pl.clock_mz=100 --out out/g
expect_bad "mistyped explore key"    "(did you mean 'sgm.blocks'?)" "" explore --budget 2 --grid sgm.blokcs=1,2 --out out/e
expect_bad "mistyped match key"      "unknown key 'sgm.windw' (did you mean 'sgm.window'?)" out/d.png $M --set sgm.windw=5
# match offers only the sgm.* keys it takes: a platform key is no guess for it
expect_bad "platform key to match"   "match takes the sgm.* keys" out/d.png $M --set pl.clock_mhz=100
"$SVP" run --frames 1 --set zzzz.qqqq=1 > stdout.txt 2> stderr.txt
if grep -q "did you mean" stderr.txt; then fail "a key near no key got a guess: $(cat stderr.txt)"; else echo "ok   no guess for a key near no key"; fi
# --help: the defaults in words, not CLI11's "INT:INT in [1 - 100000]" (issue 24)
for sub in run sweep explore; do
    "$SVP" $sub --help > stdout.txt 2>&1
    grep -- "--frames" stdout.txt | grep -q "default: the platform's firmware.frames, 3" || fail "$sub --help: no --frames default: $(grep -- --frames stdout.txt)"
    if grep -q " in \[" stdout.txt; then fail "$sub --help shows a CLI11 range: $(grep ' in \[' stdout.txt)"; fi
done
"$SVP" run --help | grep -- "--out" | grep -q "default: none" || fail "run --help: no --out default"
for sub in regress match; do
    if "$SVP" $sub --help | grep -q " in \["; then fail "$sub --help shows a CLI11 range"; fi
done
echo "ok   --help shows the defaults, no CLI11 ranges"
expect_bad "--vcd - (not stdout)"     "not '-'"                    "" run --frames 1 --vcd - --out out/x
expect_bad "--timeline -"            "not '-'"                    "" run --frames 1 --timeline - --out out/x
for sub in run sweep match regress report; do
    if v=$("$SVP" $sub --version 2> stderr.txt) && grep -q '^stereo-vp [0-9]' <<< "$v"; then echo "ok   $sub --version: $v"
    else fail "$sub --version: $v $(cat stderr.txt)"; fi
done
expect_bad "window 11 too large"     "sgm.window"      out/d.png $M --set sgm.disparities=16 --set sgm.window=11
expect_bad "P1 > P2"                 "sgm.p1"          out/d.png $M --set sgm.disparities=16 --set sgm.p1=100 --set sgm.p2=50
expect_bad "unknown key"             "foo.bar"         out/d.png $M --set sgm.disparities=16 --set foo.bar=1
expect_bad "malformed value"         "sgm.p1"          out/d.png $M --set sgm.disparities=16 --set sgm.p1=abc
expect_bad "blocks 0"                "sgm.blocks"      out/d.png $M --set sgm.disparities=16 --set sgm.blocks=0
is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }

# expect_remap_ok NAME MAP: remap of left.pgm with MAP (valid) writes a PNG, within 60 s
expect_remap_ok() {
    if timeout -s KILL 60 "$SVP" remap --in left.pgm --map "$2" --out out/r.png 2> stderr.txt && is_png out/r.png; then
        echo "ok   remap reads $1"
    else
        fail "remap of $1 ($2) failed: $(cat stderr.txt)"
    fi
    rm -rf out && mkdir out
}

expect_bad "lossy output format"      "d.jpg"           out/d.jpg match --left left.pgm --right right.pgm --set sgm.disparities=16 --out out/d.jpg
expect_bad "output folder missing"   "nodir/d.png"     ""        match --left left.pgm --right right.pgm --set sgm.disparities=16 --out nodir/d.png
expect_bad "remap: map wrong size"   "map32.yml"       out/r.png remap --in left.pgm --map map32.yml --out out/r.png
expect_bad "remap: missing map"      "nope.yml"        out/r.png remap --in left.pgm --map nope.yml --out out/r.png
expect_bad "remap: map not YAML"     "junk.pgm"        out/r.png remap --in left.pgm --map junk.pgm --out out/r.png
# OpenCV 4.6's YAML reader loops for ever on a line indented less than the
# top-level keys (fuzz/regressions/map/yaml-line-dedented-loops.yml): refused
# before OpenCV reads it, naming the line; the same map indented throughout loads.
sed 's/^map/ map/; s/^   /    /' map64.yml > map64-indented.yml
{ cat map64-indented.yml; printf 'abc-\nr\n'; } > map64-dedented.yml
expect_bad "remap: line left of the keys" "line 13 is indented less" out/r.png remap --in left.pgm --map map64-dedented.yml --out out/r.png
# ... and after a document's end (`...`) on a '-' that does not start `---`
{ cat map64.yml; printf '...\n-x\nr\n'; } > map64-dash.yml
expect_bad "remap: '-' after a document" "line 14 has '-' where a document's '---' must be" out/r.png remap --in left.pgm --map map64-dash.yml --out out/r.png
{ cat map64.yml; printf '...\n---\nextra: 1\n'; } > map64-two-docs.yml
expect_remap_ok "a map followed by a second document" map64-two-docs.yml
expect_remap_ok "a map whose keys are all indented" map64-indented.yml
expect_bad "remap: missing image"    "nope.pgm"        out/r.png remap --in nope.pgm --map map64.yml --out out/r.png
expect_bad "eval: sizes differ"      "40x48"           ""        eval --disparity left.pgm --gt narrow.pgm --gt-scale 1
expect_bad "eval: missing gt"        "nope.pgm"        ""        eval --disparity left.pgm --gt nope.pgm --gt-scale 1
expect_bad "eval: --gt-scale 1e308"  "--gt-scale 1e+308 is out of range" "" eval --disparity left.pgm --gt left.pgm --gt-scale 1e308

# positive: match on the generated pair writes a PNG of the input size
if "$SVP" match --left left.pgm --right right.pgm --set sgm.disparities=16 --out out/d.png 2> stderr.txt; then
    if [ -s out/d.png ] && is_png out/d.png; then
        echo "ok   match writes a PNG ($(wc -c < out/d.png) bytes)"
    else
        fail "match: out/d.png missing or not a PNG"
    fi
    # its size is the input size: eval against a same-size image works
    "$SVP" eval --disparity out/d.png --gt left.pgm --gt-scale 1 > /dev/null 2>&1 ||
        fail "eval of the written disparity against a 64x48 image failed"
else
    fail "match on a valid pair failed: $(cat stderr.txt)"
fi
# positive: NaN and Inf in a float ground truth are unknown pixels, like 0 (Middlebury's convention:
# Inf in its PFM files means unknown); counted, they printed "rmse nan" (issue 21). The tool reads
# float TIFF (not PFM): a 64x48 one-strip 32-bit float TIFF, ramp 1..48, SPECIAL in row 0 at x < 8.
ftiff() {  # ftiff OUT SPECIAL
    python3 -c '
import struct, sys
w, h, special = 64, 48, float(sys.argv[2])
px = b"".join(struct.pack("<%df" % w, *[special if (y == 0 and x < 8) else 1.0 + (x + y) % 48 for x in range(w)]) for y in range(h))
tags = [(256, 3, w), (257, 3, h), (258, 3, 32), (259, 3, 1), (262, 3, 1), (273, 4, 0), (277, 3, 1), (278, 3, h),
        (279, 4, len(px)), (284, 3, 1), (339, 3, 3)]
ifd = 8 + len(px)
out = bytearray(b"II*\0" + struct.pack("<I", ifd) + px + struct.pack("<H", len(tags)))
for t, typ, v in tags:
    out += struct.pack("<HHI", t, typ, 1) + (struct.pack("<HH", v, 0) if typ == 3 else struct.pack("<I", 8 if t == 273 else v))
out += struct.pack("<I", 0)
open(sys.argv[1], "wb").write(out)' "$1" "$2"
}
ftiff gt0.tif 0 && ftiff gtnan.tif nan && ftiff gtinf.tif inf
if [ -s out/d.png ] && want=$("$SVP" eval --disparity out/d.png --gt gt0.tif --gt-scale 1 2>&1); then
    for k in nan inf; do
        got=$("$SVP" eval --disparity out/d.png --gt gt$k.tif --gt-scale 1 2>&1)
        if [ "$got" = "$want" ] && ! grep -qi nan <<<"$got"; then echo "ok   eval: $k in a float ground truth is unknown ($got)"
        else fail "eval: $k in a float ground truth: '$got', expected '$want' (as 0)"; fi
    done
else
    fail "eval against a float TIFF ground truth: $want"
fi

# positive: remap with a map of the right size
if "$SVP" remap --in left.pgm --map map64.yml --out out/r.png 2> stderr.txt && is_png out/r.png; then
    echo "ok   remap writes a PNG"
else
    fail "remap with a 64x48 map failed: $(cat stderr.txt)"
fi
# no temporaries left next to the outputs
leftover=$(ls -A out | grep -v -x -e d.png -e r.png)
[ -z "$leftover" ] || fail "temporary files left in out/: $leftover"

if [ "$failures" -ne 0 ]; then
    echo "$failures check(s) failed"
    exit 1
fi
echo "all CLI checks passed"
