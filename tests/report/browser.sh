#!/usr/bin/env bash
# `stereo-vp report` in a real browser: a small run and a small sweep, their
# pages opened in headless Chromium (Debian `chromium`), and the page must
#   - log nothing on the console (no error, no uncaught exception),
#   - load every <img> (a checker script injected into a copy of the page
#     writes a marker into the DOM, read back with --dump-dom),
#   - reference no external URL (every src is a data: URI, every href a
#     fragment or a file of the folder, no http:// or https:// anywhere),
#   - render: a 1400x3000 screenshot with real content.
# Then the check itself is proved: a copy of the page with a broken script, one
# with an image that cannot load and one with a remote image must each fail it.
#   browser.sh STEREO_VP SCREENSHOT_DIR
# Screenshots: SCREENSHOT_DIR/report-run.png, report-sweep.png (not committed).
set -u
SVP="$1"
SHOTS="${2:-.}"
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROMIUM" ]; then
    echo "SKIP: chromium is not installed (scripts/install-deps.sh installs it)"
    exit 77
fi
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
mkdir -p "$SHOTS"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
t0=$(date +%s)

# browse OUT ERR ARGS...: one headless Chromium, its own profile, bounded in
# time; its process group (what this call started, nothing else) killed after.
browse() {
    local out=$1 err=$2
    shift 2
    local prof
    prof=$(mktemp -d "$T/profile.XXXXXX")
    setsid timeout -k 5 90 "$CHROMIUM" --headless --no-sandbox --disable-gpu --no-first-run --no-default-browser-check \
        --disable-extensions --disable-background-networking --disable-component-update --disable-sync --mute-audio --hide-scrollbars --user-data-dir="$prof" --enable-logging=stderr --v=0 "$@" >"$out" 2>"$err" &
    local pid=$!
    wait "$pid"
    local rc=$?
    kill -KILL -- "-$pid" 2>/dev/null
    rm -rf "$prof"
    return $rc
}

# The checker: after the load event, every image must be complete with a size.
CHECKER='<script>window.addEventListener("load",function(){var im=document.images,b=[];for(var i=0;i<im.length;i++){if(!(im[i].complete&&im[i].naturalWidth>0))b.push(im[i].alt||("#"+i));}var m=document.createElement("div");m.id="svp-check";m.textContent="IMAGES "+im.length+" BAD "+b.length+" ["+b.join(",")+"]";document.body.appendChild(m);});</script>'

# check_static PAGE FOLDER: no external reference. Prints the problems.
check_static() {
    local page=$1 folder=$2 bad=0
    if grep -n -o -i -E '.{0,40}https?://.{0,40}' "$page" | head -3 | grep .; then bad=1; fi
    # every src= is a data: URI
    if grep -o -i -E '\ssrc="[^"]*"' "$page" | grep -v -i -E 'src="data:' | head -3 | grep .; then bad=1; fi
    # every href= is a fragment or a file of the folder
    while read -r h; do
        case "$h" in
            '#'*) ;;
            *) [ -f "$(dirname "$page")/$h" ] || { echo "href to a missing or external target: $h"; bad=1; } ;;
        esac
    done < <(grep -o -E 'href="[^"]*"' "$page" | sed -E 's/^href="(.*)"$/\1/')
    if grep -q -i -E '<link|@import|url\([^#)]' "$page"; then echo "a stylesheet link, @import or url() that leaves the page"; bad=1; fi
    return $bad
}

# check_browser PAGE: console silent and every image loaded. Prints the problems.
check_browser() {
    local page=$1 bad=0
    local copy="${page%.html}.check.html"
    # the checker goes just before </body> (the page's last one)
    sed "s@</body>@${CHECKER//&/\\&}</body>@" "$page" >"$copy"
    browse "$T/dom" "$T/err" --dump-dom "file://$copy"
    local rc=$?
    rm -f "$copy"
    if [ $rc -ne 0 ]; then echo "chromium exited $rc: $(grep -v dbus "$T/err" | tail -2)"; return 1; fi
    if grep -E ':CONSOLE|Uncaught' "$T/err" | head -5 | grep .; then bad=1; fi
    local marker
    marker=$(grep -o 'id="svp-check">IMAGES [0-9]* BAD [0-9]* \[[^]]*\]' "$T/dom" | sed 's/^id="svp-check">//')
    if [ -z "$marker" ]; then echo "no image check in the DOM (the checker did not run)"; return 1; fi
    local want
    want=$(grep -o '<img ' "$page" | wc -l)
    case "$marker" in
        "IMAGES $want BAD 0 []") ;;
        *) echo "images: $marker (the page has $want)"; bad=1 ;;
    esac
    return $bad
}

# check_screenshot PAGE PNG
check_screenshot() {
    local page=$1 png=$2
    rm -f "$png"
    browse "$T/out" "$T/err" --screenshot="$png" --window-size=1400,3000 "file://$page" || {
        echo "chromium failed on the screenshot"
        return 1
    }
    [ -s "$png" ] || { echo "no screenshot written"; return 1; }
    # 1400x3000, and content: many colours, and most rows not blank
    "$PY" - "$png" <<'EOF'
import sys
import cv2
import numpy as np
im = cv2.imread(sys.argv[1])
if im is None or im.shape[:2] != (3000, 1400):
    sys.exit("screenshot is not a 1400x3000 PNG: %s" % (None if im is None else im.shape,))
colours = len(np.unique(im.reshape(-1, 3), axis=0))
rows = (im.std(axis=(1, 2)) > 4).mean()
if colours < 500 or rows < 0.5 or im.std() < 15:
    sys.exit("screenshot looks empty: %d colours, %.0f %% rows with content, std %.1f" % (colours, 100 * rows, im.std()))
print("screenshot %s: %d colours, %.0f %% rows with content" % (sys.argv[1], colours, 100 * rows))
EOF
}

# ---- a small run (with its VCD and timeline) and a small sweep
"$SVP" run --frames 3 --out "$T/run" --vcd "$T/run/waves.vcd" --timeline "$T/run/timeline.json" -q >/dev/null 2>"$T/run.err" ||
    { echo "FAIL: run: $(cat "$T/run.err")"; exit 1; }
"$SVP" sweep --grid sgm.blocks=1,5 --grid pl.clock_mhz=100,150 --frames 2 --jobs 2 --out "$T/sweep" >/dev/null 2>"$T/sweep.err" ||
    { echo "FAIL: sweep: $(tail -1 "$T/sweep.err")"; exit 1; }
t1=$(date +%s)

for kind in run sweep; do
    page="$T/$kind/report.html"
    if ! "$SVP" report "$T/$kind" --json >"$T/$kind.json" 2>"$T/$kind.rerr"; then
        echo "FAIL: report $kind: $(cat "$T/$kind.rerr")"; fail=1; continue
    fi
    if ! "$PY" -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['kind']==sys.argv[2] and j['out'].endswith('report.html'), j" \
         "$T/$kind.json" "$kind"; then
        echo "FAIL: report $kind --json"; fail=1
    fi
    [ -s "$page" ] || { echo "FAIL: $kind: no page"; fail=1; continue; }
    # what the page must hold
    case $kind in
        run) need=('id="summary"' 'id="resources"' 'id="frames"' 'id="latency"' 'href="waves.vcd"' 'href="timeline.json"'
                   'Latency per frame' 'ground truth' 'data:image/png;base64') ;;
        sweep) need=('id="points"' 'id="pareto"' 'fps vs total power' 'fps vs BRAM' '<title>sgm.blocks=5 pl.clock_mhz=150'
                     'class="p-front' 'class="inlined"' 'href="sweep.csv"') ;;
    esac
    for n in "${need[@]}"; do
        grep -q -F -- "$n" "$page" || { echo "FAIL: $kind page lacks $n"; fail=1; }
    done
    if msg=$(check_static "$page" "$T/$kind"); then echo "ok   $kind: no external reference"; else echo "FAIL: $kind: $msg"; fail=1; fi
    if msg=$(check_browser "$page"); then echo "ok   $kind: console silent, every image loads"; else echo "FAIL: $kind: $msg"; fail=1; fi
    if msg=$(check_screenshot "$page" "$SHOTS/report-$kind.png"); then echo "ok   $kind: $msg"; else echo "FAIL: $kind: $msg"; fail=1; fi
done
t2=$(date +%s)

# ---- the checks catch what they are for (mutations of the run's page)
page="$T/run/report.html"
m="$T/run/mutant.html"
sed 's#</main>#<script>notAFunction();</script></main>#' "$page" >"$m"
if check_browser "$m" >/dev/null; then echo "FAIL: a page with a broken script passed the console check"; fail=1
else echo "ok   mutation caught: broken script"; fi
sed 's#</main>#<img src="data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAA" alt="truncated"></main>#' "$page" >"$m"
if check_browser "$m" >/dev/null; then echo "FAIL: a page with an image that cannot load passed the image check"; fail=1
else echo "ok   mutation caught: image that does not load"; fi
sed 's#</main>#<img src="https://example.invalid/x.png" alt="remote"></main>#' "$page" >"$m"
if check_static "$m" "$T/run" >/dev/null; then echo "FAIL: a page with a remote image passed the static check"; fail=1
else echo "ok   mutation caught: remote image"; fi
sed 's#</main>#<a href="../elsewhere/missing.vcd">x</a></main>#' "$page" >"$m"
if check_static "$m" "$T/run" >/dev/null; then echo "FAIL: a page with a link out of the folder passed the static check"; fail=1
else echo "ok   mutation caught: link to a missing file"; fi
rm -f "$m"
t3=$(date +%s)
echo "times: run + sweep $((t1 - t0)) s, reports and browser checks $((t2 - t1)) s, mutations $((t3 - t2)) s"
exit $fail
