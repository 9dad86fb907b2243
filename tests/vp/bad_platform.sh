#!/usr/bin/env bash
# Bad platform input is refused before simulation: non-zero exit, one line
# on stderr naming the problem, no output folder.
set -u
SVP="$1"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
expect_refused() {  # WORD ARGS...: stderr must name WORD
    local word="$1"; shift
    rm -rf "$T/out"
    "$SVP" run --out "$T/out" "$@" >"$T/stdout" 2>"$T/stderr"
    local rc=$? lines
    lines=$(wc -l <"$T/stderr")
    if [ $rc -eq 0 ] || [ "$lines" -ne 1 ] || ! grep -qi -- "$word" "$T/stderr" || [ -e "$T/out" ] || ls -a "$T" | grep -q partial; then
        echo "FAIL ($*): rc=$rc lines=$lines: $(head -c 300 "$T/stderr")"; fail=1
    else
        echo "ok   ($*): $(cat "$T/stderr")"
    fi
}
expect_refused "overlaps" --set vga.base=0x43C20000
expect_refused "sgm.blocks" --set sgm.blocks=0
expect_refused "does not fit" --set sgm.blocks=8
expect_refused "unknown key" --set foo.bar=1
expect_refused "out of range" --set pl.clock_mhz=0
expect_refused "not a number" --set ddr.read_latency_ns=fast
expect_refused "outside M_AXI_GP0" --set sgm.base=0x7FFC0000
printf 'sgm:\n  blocks: 5\n  blcks: 3\n' >"$T/bad.yml"
expect_refused "blcks" --platform "$T/bad.yml"
printf 'sgm: [1, 2\n' >"$T/broken.yml"
expect_refused "YAML" --platform "$T/broken.yml"
expect_refused "no such platform" --platform "$T/missing.yml"
# an image pair of the wrong size for the platform
printf 'P5\n32 24\n255\n' >"$T/small.pgm"; head -c 768 /dev/zero >>"$T/small.pgm"
expect_refused "platform is 640x480" --left "$T/small.pgm" --right "$T/small.pgm"
expect_refused "no such file" --left "$T/none.png" --right "$T/small.pgm"
expect_refused "PL-to-PS interrupts" --set platform.device=xc7z045 --set sgm.blocks=16
exit $fail
