#!/usr/bin/env bash
# `make run` on a fresh clone writes out/run with no out/ folder yet (issue 11):
# a run creates missing parent folders of --out (SPEC 12a).
set -u
SVP="$1"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
"$SVP" run --frames 1 --out "$T/a/b/run" >"$T/stdout" 2>"$T/stderr"
rc=$?
if [ $rc -ne 0 ] || [ ! -f "$T/a/b/run/report.json" ] || [ ! -f "$T/a/b/run/disparity_0000.png" ]; then
    echo "FAIL: run into a missing parent folder: rc=$rc $(head -c 300 "$T/stderr")"; fail=1
else
    echo "ok   run --out with missing parents"
fi
# --vcd and --timeline inside --out: written into the run's staging folder and
# moved with it, for a new folder and for one that replaces an earlier run
# (they were lost: "parent folder does not exist", or exit 3 on the rename)
for pass in new again; do
    "$SVP" run --frames 2 --out "$T/tr" --vcd "$T/tr/waves.vcd" --timeline "$T/tr/timeline.json" >"$T/stdout" 2>"$T/stderr"
    rc=$?
    if [ $rc -ne 0 ] || [ ! -s "$T/tr/waves.vcd" ] || [ ! -s "$T/tr/waves.gtkw" ] || [ ! -s "$T/tr/timeline.json" ] || [ ! -f "$T/tr/report.json" ] ||
       ! grep -qxF "[dumpfile] \"$T/tr/waves.vcd\"" "$T/tr/waves.gtkw" ||
       ls -a "$T" | grep -q partial; then
        echo "FAIL: --vcd/--timeline inside --out ($pass): rc=$rc $(head -c 300 "$T/stderr")"; fail=1
    else
        echo "ok   --vcd/--timeline inside --out ($pass)"
    fi
done
# a timeline past its cap (--timeline-max-events): the file says truncated and so does stderr,
# in one line, with the figures the file holds (it was only "truncated": true inside the file)
"$SVP" run --frames 1 --set image.width=320 --set image.height=240 --timeline "$T/cap.json" --timeline-max-events 100 -q \
    --out "$T/cap" >"$T/stdout" 2>"$T/stderr"
rc=$?
read -r kept dropped trunc <<< "$(python3 -c 'import json,sys; o=json.load(open(sys.argv[1]))["otherData"]; print(o["max_events"], o["dropped_events"], o["truncated"])' "$T/cap.json" 2>/dev/null)"
if [ $rc -ne 0 ] || [ "$trunc" != True ] || [ "$kept" != 100 ] || [ "$(grep -c warning "$T/stderr")" -ne 1 ] ||
   ! grep -q "cap.json: truncated at 100 spans, $dropped more dropped" "$T/stderr"; then
    echo "FAIL: a truncated timeline is not reported on stderr: rc=$rc file=($kept $dropped $trunc) $(head -c 300 "$T/stderr")"; fail=1
else
    echo "ok   a truncated timeline is said on stderr ($(cat "$T/stderr"))"
fi
"$SVP" run --frames 1 --set image.width=320 --set image.height=240 --timeline "$T/nocap.json" -q --out "$T/nocap" >"$T/stdout" 2>"$T/stderr"
if [ $? -ne 0 ] || grep -q warning "$T/stderr"; then
    echo "FAIL: an untruncated timeline warned: $(head -c 300 "$T/stderr")"; fail=1
fi
for bad in "--timeline $T/tr/report.json" "--vcd $T/tr/x.vcd --timeline $T/tr/x.vcd" "--vcd $T/tr/x.vcd --timeline $T/tr/x.gtkw"; do
    # shellcheck disable=SC2086
    "$SVP" run --frames 1 --out "$T/tr" $bad >"$T/stdout" 2>"$T/stderr"
    rc=$?
    if [ $rc -ne 2 ] || [ "$(wc -l <"$T/stderr")" -ne 1 ] || [ ! -s "$T/tr/waves.vcd" ]; then
        echo "FAIL: run $bad: rc=$rc $(head -c 300 "$T/stderr")"; fail=1
    else
        echo "ok   refused: $(cat "$T/stderr")"
    fi
done
# the save file beside a VCD outside --out goes with it; one that stereo-vp did not write (a layout
# GTKWave saved over it) is replaced too, and said on stderr
small="--frames 1 --set image.width=320 --set image.height=240 -q"
# shellcheck disable=SC2086
"$SVP" run $small --vcd "$T/w.vcd" >"$T/stdout" 2>"$T/stderr" && first=$(head -1 "$T/w.gtkw") && [ ! -s "$T/stderr" ] &&
    printf '[*]\n[*] GTKWave Analyzer\n[dumpfile] "%s"\n' "$T/w.vcd" >"$T/w.gtkw" &&
    "$SVP" run $small --vcd "$T/w.vcd" >"$T/stdout" 2>"$T/stderr"
if [ $? -ne 0 ] || [ "$(head -1 "$T/w.gtkw")" != "$first" ] || [ "$(wc -l <"$T/stderr")" -ne 1 ] ||
   ! grep -qF "w.gtkw: replaced a save file stereo-vp had not written" "$T/stderr" || ls -a "$T" | grep -q partial; then
    echo "FAIL: the save file beside an outside VCD: $(head -1 "$T/w.gtkw") $(head -c 300 "$T/stderr")"; fail=1
else
    echo "ok   save file beside an outside VCD: $(cat "$T/stderr")"
fi
# two runs into one --out at once (issue 21): both exited 0 and the first said "results in DIR"
# while the second had replaced its files. Now the second is refused while the first holds the folder.
"$SVP" run --frames 3 --out "$T/both" >"$T/a.out" 2>"$T/a.err" &
a=$!
while kill -0 $a 2> /dev/null && [ ! -e "$T/.both.lock" ]; do sleep 0.05; done  # (no time cap, issue 21)
"$SVP" run --frames 1 --out "$T/both" >"$T/b.out" 2>"$T/b.err"
rb=$?
wait $a
ra=$?
if [ $rb -ne 2 ] || [ "$(wc -l <"$T/b.err")" -ne 1 ] || ! grep -qF "both: is in use by another run (pid $a)" "$T/b.err" || [ -s "$T/b.out" ]; then
    echo "FAIL: second run into a folder in use: rc=$rb $(head -c 300 "$T/b.err")"; fail=1
elif [ $ra -ne 0 ] || [ ! -f "$T/both/disparity_0002.png" ] || [ -e "$T/.both.lock" ] || ls -a "$T" | grep -q partial; then
    echo "FAIL: the first run: rc=$ra, frames: $(ls "$T/both" 2>&1 | tr '\n' ' '), lock left: $([ -e "$T/.both.lock" ] && echo yes || echo no)"; fail=1
else
    echo "ok   concurrent runs into one --out: $(cat "$T/b.err"); the first kept its files"
fi
# a rerun into the folder says what it replaced, naming what this run did not write again (issue 24:
# waves.vcd and timeline.json went silently; the VCD's save file goes with it)
"$SVP" run --frames 1 --out "$T/re" --vcd "$T/re/waves.vcd" --timeline "$T/re/timeline.json" >"$T/stdout" 2>"$T/stderr"
"$SVP" run --frames 1 --out "$T/re" >"$T/stdout" 2>"$T/stderr"
if [ $? -ne 0 ] || ! grep -q "re: replaced the earlier run ([0-9]* files); not written by this run, so gone: timeline.json, waves.gtkw, waves.vcd$" "$T/stderr" ||
   [ -e "$T/re/waves.vcd" ] || [ -e "$T/re/waves.gtkw" ]; then
    echo "FAIL: rerun into --out: $(head -c 300 "$T/stderr")"; fail=1
else
    echo "ok   rerun into --out: $(grep 'replaced' "$T/stderr")"
fi
"$SVP" run --frames 1 --out "$T/re" >"$T/stdout" 2>"$T/stderr"
if ! grep -q "re: replaced the earlier run ([0-9]* files)$" "$T/stderr"; then
    echo "FAIL: rerun writing the same files: $(head -c 300 "$T/stderr")"; fail=1
else
    echo "ok   rerun writing the same files: nothing named as gone"
fi
exit $fail
