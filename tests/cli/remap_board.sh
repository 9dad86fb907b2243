#!/usr/bin/env bash
# The remap IP as the board computes it (SPEC 7, issue 19), through the
# command line, against the board's own records (../shared/reference/fpga/remap:
# the raw frames its two remap_hls IPs read and the rectified frames they
# wrote, through the ELP maps' DDR words in reference/board/*.bin):
#  - `stereo-vp remap --map X.bin` (default remap.arithmetic=board) equals every
#    pixel of both captures, left and right;
#  - `--set remap.arithmetic=opencv` equals cv2.remap of the same map words
#    (decoded independently here in numpy), and is not the board's;
#  - `run --left-map/--right-map X.bin` on a capture's raw pair: the platform's
#    remap IPs (map words in DDR, AXI reads) compute what `remap` + `match` do;
#  - refusals: unknown key, bad value, a .bin of the wrong size, in one line,
#    exit 2, no output file.
# Exit 77 (CTest SKIP_RETURN_CODE) when the shared reference folder is absent.
#
# usage: bash remap_board.sh /path/to/stereo-vp SHARED_DIR
set -u
SVP=$(readlink -f "${1:?usage: remap_board.sh STEREO_VP SHARED_DIR}")
SHARED=$(readlink -f "${2:?usage: remap_board.sh STEREO_VP SHARED_DIR}")
REF=$SHARED/reference
[ -x "$SVP" ] || { echo "not executable: $SVP"; exit 2; }
if [ ! -f "$REF/fpga/remap/52fe7f8_raw_iml.png" ] || [ ! -f "$REF/board/elp640_left_rmap.bin" ]; then
    echo "SKIP: $REF/fpga/remap or $REF/board not found (shared reference folder absent)"
    exit 77
fi
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 2
PY=python3
[ -x /usr/bin/python3 ] && PY=/usr/bin/python3  # Debian's, with numpy and python3-opencv

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

# differing A B: how many pixels of the two 8-bit images differ
differing() {
    "$PY" - "$1" "$2" <<'EOF'
import sys, cv2, numpy as np
a = cv2.imread(sys.argv[1], cv2.IMREAD_UNCHANGED)
b = cv2.imread(sys.argv[2], cv2.IMREAD_UNCHANGED)
print(-1 if a is None or b is None or a.shape != b.shape or a.dtype != b.dtype else int(np.count_nonzero(a != b)))
EOF
}

# cv_remap RAW BIN OUT: cv2.remap (INTER_LINEAR, border 0) through the .bin words,
# decoded here from the layout [31:21] y, [20:10] x, [9:0] fy*32 + fx
cv_remap() {
    "$PY" - "$1" "$2" "$3" <<'EOF'
import sys, cv2, numpy as np
raw = cv2.imread(sys.argv[1], cv2.IMREAD_UNCHANGED)
h, w = raw.shape
words = np.fromfile(sys.argv[2], dtype="<u4").reshape(h, w)
m1 = np.stack([(words >> 10) & 0x7FF, words >> 21], axis=-1).astype(np.int16)
m2 = (words & 0x3FF).astype(np.uint16)
cv2.imwrite(sys.argv[3], cv2.remap(raw, m1, m2, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0))
EOF
}

for cap in 52fe7f8 6c84c44; do
    for side in left right; do
        tag=iml; [ $side = right ] && tag=imr
        raw=$REF/fpga/remap/${cap}_raw_$tag.png rec=$REF/fpga/remap/${cap}_rec_$tag.png bin=$REF/board/elp640_${side}_rmap.bin
        if ! "$SVP" remap --in "$raw" --map "$bin" --out b.png 2>err.txt; then
            fail "$cap $side: remap exited non-zero: $(head -1 err.txt)"
            continue
        fi
        n=$(differing b.png "$rec")
        [ "$n" = 0 ] && ok "$cap $side: remap (board arithmetic) equals the board's rectified frame (0 of 307200 differ)" ||
            fail "$cap $side: $n pixels differ from the board's rectified frame"
        "$SVP" remap --in "$raw" --map "$bin" --set remap.arithmetic=opencv --out o.png 2>err.txt ||
            fail "$cap $side: remap --set remap.arithmetic=opencv: $(head -1 err.txt)"
        cv_remap "$raw" "$bin" cv.png
        n=$(differing o.png cv.png)
        [ "$n" = 0 ] && ok "$cap $side: remap.arithmetic=opencv equals cv2.remap" || fail "$cap $side: opencv arithmetic: $n differ from cv2.remap"
        n=$(differing o.png "$rec")
        [ "$n" -gt 153600 ] && ok "$cap $side: cv2.remap differs from the board on $n pixels (not the board's arithmetic)" ||
            fail "$cap $side: cv2.remap differs from the board on only $n pixels"
    done
done

# --json names the arithmetic
out=$("$SVP" remap --in "$REF/fpga/remap/52fe7f8_raw_iml.png" --map "$REF/board/elp640_left_rmap.bin" --out j.png --json)
case "$out" in *'"arithmetic": "board"'*) ok "remap --json names the arithmetic" ;; *) fail "remap --json: $out" ;; esac

# the platform: raw capture pair through the .bin maps, one frame, one block
# (the remap IPs read the map words and raw frames over AXI from DDR)
cap=52fe7f8
if "$SVP" run --quiet --left "$REF/fpga/remap/${cap}_raw_iml.png" --right "$REF/fpga/remap/${cap}_raw_imr.png" \
        --left-map "$REF/board/elp640_left_rmap.bin" --right-map "$REF/board/elp640_right_rmap.bin" \
        --set sgm.blocks=1 --frames 1 --out run >run.txt 2>err.txt; then
    "$SVP" match --left "$REF/fpga/remap/${cap}_rec_iml.png" --right "$REF/fpga/remap/${cap}_rec_imr.png" \
        --set sgm.blocks=1 --out m.png 2>err.txt || fail "match of the board's rectified pair: $(head -1 err.txt)"
    n=$(differing run/disparity_0000.png m.png)
    [ "$n" = 0 ] && ok "run --left-map/--right-map .bin: disparity = match of the board's own rectified pair" ||
        fail "run through the .bin maps: $n disparity pixels differ from match of the board's rectified pair"
else
    fail "run --left-map/--right-map .bin exited non-zero: $(head -1 err.txt)"
fi

# refusals: one line on stderr, exit 2, no output
refuse() {
    local want=$1
    shift
    rm -f r.png
    "$SVP" "$@" >/dev/null 2>err.txt
    local rc=$? lines
    lines=$(wc -l <err.txt)
    if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && grep -q -- "$want" err.txt && [ ! -e r.png ] && [ ! -e rr ]; then
        ok "refused: $want"
    else
        fail "expected exit 2 and one line with '$want', got rc=$rc, $lines lines: $(head -2 err.txt)"
    fi
}
RAW=$REF/fpga/remap/52fe7f8_raw_iml.png BIN=$REF/board/elp640_left_rmap.bin
refuse "unknown key 'remap.cycles'" remap --in "$RAW" --map "$BIN" --set remap.cycles=3 --out r.png
refuse "remap.arithmetic = nearest is not one of board, opencv" remap --in "$RAW" --map "$BIN" --set remap.arithmetic=nearest --out r.png
head -c 1228796 "$BIN" >short.bin
refuse "is 1228800 bytes (4 per pixel); this file has 1228796 bytes" remap --in "$RAW" --map short.bin --out r.png
"$PY" -c "import cv2, numpy as np; cv2.imwrite('small.png', np.zeros((240, 320), np.uint8))"
refuse "a board DDR map for 320x240 is 307200 bytes" remap --in small.png --map "$BIN" --out r.png
refuse "--left-map and --right-map go together" run --left "$RAW" --right "$RAW" --left-map "$BIN" --out rr
refuse "--calib and --left-map/--right-map are alternatives" run --left "$RAW" --right "$RAW" --left-map "$BIN" \
    --right-map "$BIN" --calib "$REF/board/zed_left_calibration.yml" --out rr
refuse "this file has 1228796 bytes" run --left "$RAW" --right "$RAW" --left-map short.bin --right-map "$BIN" --out rr
refuse "remap.arithmetic = 'exact' is not one of board, opencv" run --set remap.arithmetic=exact --out rr

echo "remap_board: $failures failure(s)"
[ $failures -eq 0 ]
