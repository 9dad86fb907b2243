#!/usr/bin/env bash
# Issue 11: what a run leaves behind. An output folder holds that run's files
# only; SIGINT/SIGTERM stop run and regress (exit 130/143, children stopped,
# temporary files removed, --out as it was); a full disk (a file-size limit:
# writes fail with EFBIG like ENOSPC) fails in one line with nothing left.
set -u
SVP=$(readlink -f "${1:?usage: outputs.sh STEREO_VP [TRACES]}")
TRACES="${2:-}"; [ -n "$TRACES" ] && TRACES=$(readlink -f "$TRACES")
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
mkdir -p "$T/tmp"
export TMPDIR="$T/tmp"
cd "$T" || exit 2
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }
leftovers() { find "$T" -name '.*partial*' -o -name '.*.old-*' -o -name '.*tmp*' | grep -v "^$T/tmp$"; ls -A "$T/tmp"; }

# ---- a rerun into the same folder keeps nothing of the earlier run
"$SVP" run --frames 2 --out o >/dev/null 2>&1 && "$SVP" run --frames 1 --out o >/dev/null 2>&1
if [ -f o/disparity_0000.png ] && [ ! -e o/disparity_0001.png ] && grep -q '"frames": 1,' o/report.json; then
    ok "rerun: only the new run's files"
else
    bad "rerun: $(ls o | tr '\n' ' ')"
fi

# ---- signals during run: previous --out intact, no partial files, exit 128+sig
for sig in INT TERM; do
    before=$(cd o && sha256sum * | sha256sum)
    "$SVP" run --frames 400 --out o --vcd w.vcd --timeline t.json >/dev/null 2>"$T/err" &
    pid=$!
    while kill -0 $pid 2> /dev/null && ! ls -a | grep -q '.w.vcd.partial'; do sleep 0.05; done  # (no time cap, issue 21)
    sleep 0.5
    kill -$sig $pid
    wait $pid
    rc=$?
    want=$([ $sig = INT ] && echo 130 || echo 143)
    after=$(cd o && sha256sum * | sha256sum)
    left=$(leftovers)
    if [ $rc -eq $want ] && [ "$before" = "$after" ] && [ -z "$left" ] && [ ! -e w.vcd ] && [ ! -e w.gtkw ] && [ ! -e t.json ] && [ "$(wc -l <"$T/err")" -eq 1 ]; then
        ok "run SIG$sig: exit $rc, --out unchanged, nothing left: $(cat "$T/err")"
    else
        bad "run SIG$sig: exit $rc (want $want), out same: $([ "$before" = "$after" ] && echo yes || echo no), left: $left, stderr: $(head -c 200 "$T/err")"
    fi
done

# ---- SIGTERM to regress: children stopped, work folders removed, references untouched
if [ -n "$TRACES" ] && [ -d "$TRACES" ]; then
    cp -r "$TRACES" tr
    refs=$(cd tr && find . -type f | LC_ALL=C sort | xargs sha256sum | sha256sum)
    "$SVP" regress tr --jobs 2 >/dev/null 2>"$T/err" &
    pid=$!
    # until a scenario's child runs (not a fixed 1.5 s: a faster run finished before it, issue 21/23)
    while kill -0 $pid 2> /dev/null && [ -z "$(pgrep -P $pid)" ]; do sleep 0.01; done
    kill -TERM $pid
    wait $pid
    rc=$?
    sleep 0.2
    children=$(pgrep -f "$T/tmp" || true)
    now=$(cd tr && find . -type f | LC_ALL=C sort | xargs sha256sum | sha256sum)
    left=$(ls -A "$T/tmp")
    if [ $rc -eq 143 ] && [ -z "$children" ] && [ -z "$left" ] && [ "$refs" = "$now" ]; then
        ok "regress SIGTERM: exit 143, no child left, no work folder, references unchanged"
    else
        bad "regress SIGTERM: exit $rc, children: $children, left: $left, refs same: $([ "$refs" = "$now" ] && echo yes || echo no)"
    fi
    rm -rf tr
fi

# ---- full disk: every write checked (file-size limit; SIGXFSZ ignored by the tool)
full() {  # KB WHAT ARGS...
    local kb="$1" what="$2"; shift 2
    rm -rf f
    ( ulimit -f "$kb"; exec "$SVP" "$@" ) >/dev/null 2>"$T/err"
    local rc=$? left
    left=$(leftovers)
    if [ $rc -eq 2 ] && [ "$(wc -l <"$T/err")" -eq 1 ] && [ ! -e f ] && [ ! -e f.vcd ] && [ ! -e f.gtkw ] && [ -z "$left" ] && grep -q "$what" "$T/err"; then
        ok "full disk ($*): $(cat "$T/err")"
    else
        bad "full disk ($*): exit $rc, left: $left, out: $(ls f 2>/dev/null | tr '\n' ' '), stderr: $(head -c 300 "$T/err")"
    fi
}
full 200 "f.vcd" run --frames 2 --vcd f.vcd
full 20 "f/" run --frames 1 --out f
full 1 "f.png" match --left o/camera_left_0000.png --right o/camera_right_0000.png --out f.png
exit $fail
