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
    if [ $rc -ne 0 ] || [ ! -s "$T/tr/waves.vcd" ] || [ ! -s "$T/tr/timeline.json" ] || [ ! -f "$T/tr/report.json" ] ||
       ls -a "$T" | grep -q partial; then
        echo "FAIL: --vcd/--timeline inside --out ($pass): rc=$rc $(head -c 300 "$T/stderr")"; fail=1
    else
        echo "ok   --vcd/--timeline inside --out ($pass)"
    fi
done
for bad in "--timeline $T/tr/report.json" "--vcd $T/tr/x.vcd --timeline $T/tr/x.vcd"; do
    # shellcheck disable=SC2086
    "$SVP" run --frames 1 --out "$T/tr" $bad >"$T/stdout" 2>"$T/stderr"
    rc=$?
    if [ $rc -ne 2 ] || [ "$(wc -l <"$T/stderr")" -ne 1 ] || [ ! -s "$T/tr/waves.vcd" ]; then
        echo "FAIL: run $bad: rc=$rc $(head -c 300 "$T/stderr")"; fail=1
    else
        echo "ok   refused: $(cat "$T/stderr")"
    fi
done
exit $fail
