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
exit $fail
