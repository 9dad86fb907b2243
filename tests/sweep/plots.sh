#!/usr/bin/env bash
# The plots for a slide (issue 24 item 3): the rules that can be read off the gnuplot scripts
# sweep and explore keep beside their plots (check_plots.py: legend outside, ranges from 0 and
# gnuplot's drawn ranges never below 0, own point and dash type per series, y labels in words
# with units, an SVG beside every PNG, the one Pareto style, point labels naming the keys), the
# files themselves, and the report page's Pareto charts in the gnuplot plots' colours. Each
# check is shown to catch what it is for on a mutated script.
# Usage: plots.sh path/to/stereo-vp [python3]
set -u
VP=${1:?usage: plots.sh path/to/stereo-vp [python3]}
PY=${2:-python3}
HERE=$(cd "$(dirname "$0")" && pwd)
CHECK=("$PY" "$HERE/check_plots.py")
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v gnuplot > /dev/null || { echo "gnuplot is not installed: skipped"; exit 77; }

# --- a sweep of three keys: 6 blocks do not fit the Zedboard (crosses), 100 and 150 MHz give
# the same BRAM (the lines coincide), the faster DDR costs power for no fps (dominated points)
LABELS='^blocks=[0-9]+, [0-9]+ MHz, DDR [0-9]+ MT/s$'
"$VP" sweep --grid sgm.blocks=1,2,6 --grid pl.clock_mhz=100,150 --grid ddr.mt_s=533,1066 --frames 1 --jobs 2 --out "$T/sw" 2> "$T/sw.log" ||
    { cat "$T/sw.log"; fail "sweep exited non-zero"; }
"${CHECK[@]}" --run --labels "$LABELS" "$T/sw/sweep-plots.gp" || fail "the sweep's plots break a rule"
for p in "$T"/sw/*.png; do
    [ -s "${p%.png}.svg" ] || fail "$(basename "$p") has no SVG beside it"
done
[ "$(ls "$T"/sw/*.png | wc -l)" -eq 8 ] || fail "expected 8 PNG plots (fps and summary per key, Pareto, BRAM): $(ls "$T/sw")"
echo "ok: sweep plots"

# --- explore: its front plots' script and the sweep's over its folder
"$VP" explore --objectives fps,power --budget 8 --grid sgm.blocks=1:3 --grid pl.clock_mhz=100,150 --set image.width=320 \
    --set image.height=240 --frames 1 --jobs 2 --out "$T/ex" 2> "$T/ex.log" || { cat "$T/ex.log"; fail "explore exited non-zero"; }
[ -s "$T/ex/front-plots.gp" ] || fail "explore kept no front-plots.gp"
"${CHECK[@]}" --run --labels '^blocks=[0-9]+, [0-9]+ MHz$' "$T/ex/front-plots.gp" "$T/ex/sweep-plots.gp" || fail "explore's plots break a rule"
mkdir "$T/replot" && cp "$T/ex/front-plots.gp" "$T/replot/"
(cd "$T/replot" && gnuplot front-plots.gp) 2> "$T/replot.log" || fail "gnuplot front-plots.gp failed: $(cat "$T/replot.log")"
[ -s "$T/replot/front.png" ] && [ -s "$T/replot/front.svg" ] || fail "front-plots.gp did not make front.png and front.svg"
echo "ok: explore plots, front-plots.gp reruns"

# --- one Pareto style: the report page's charts in the gnuplot plots' colours
"$VP" report "$T/sw" > /dev/null 2> "$T/rep.log" || fail "report: $(cat "$T/rep.log")"
style() { grep -o -m1 "[$]$1 using 1:2 with points[^,]*" "$T/sw/sweep-plots.gp" | head -1 | sed -n 's/.*lc rgb "\(#[0-9a-f]*\)".*/\1/p'; }
front=$(style P) dom=$(style F) inf=$(style INF)
[ -n "$front" ] && [ -n "$dom" ] && [ -n "$inf" ] || fail "no front/dominated/infeasible style in the Pareto plot: '$front' '$dom' '$inf'"
page="$T/sw/report.html"
for need in "class=\"p-front pt\" style=\"fill:$front\"" "class=\"p-ok pt\" style=\"fill:$dom\"" "class=\"p-bad pt\" style=\"stroke:$inf\"" \
            "class=\"front-line\" style=\"fill:none;stroke:$front" 'Frame rate (frames/s)' 'Total power (W)' 'BRAM used (36 Kb blocks)'; do
    grep -q -F -- "$need" "$page" || fail "the report's Pareto chart lacks $need (the gnuplot plots' style)"
done
echo "ok: the report's Pareto charts in the plots' style ($front front, $dom dominated, $inf does not fit)"

# --- the checks catch what they are for: each mutation of the sweep's script must fail
G="$T/sw/sweep-plots.gp"
mutant() {  # NAME EXPECTED-MESSAGE SED-SCRIPT
    sed -e "$3" "$G" > "$T/m.gp"
    cmp -s "$G" "$T/m.gp" && fail "mutation '$1' changed nothing"
    if out=$("${CHECK[@]}" --run --labels "$LABELS" "$T/m.gp" 2>&1); then fail "mutation '$1' passed the checks"; fi
    grep -q -- "$2" <<< "$out" || fail "mutation '$1': no '$2' in: $out"
}
mutant "key inside" "inside the graph" 's/^set key outside right top.*/set key inside right top/'
mutant "key default" "gnuplot's default" '/^set key outside right top/d'
mutant "y from auto" "does not start at 0" '0,/^set yrange \[0:\*\]/s//set yrange [*:*]/'
mutant "bottom offset" "below 0" 's/^set offsets graph 0.05, graph 0.05, graph 0.1, 0$/set offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1/'
mutant "same dash" "the dash type of" 's/ dt 2 pt 4 / dt 1 pt 4 /'
mutant "same point" "the point type of" 's/ dt 2 pt 4 / dt 2 pt 7 /'
mutant "ylabel no unit" "unit in parentheses" 's/^set ylabel "Frame rate (frames\/s)"/set ylabel "Frame rate"/'
mutant "ylabel column" "unit in parentheses" 's/^set ylabel "Total power (W)"/set ylabel "power_w.total (W)"/'
mutant "no svg" "has no SVG beside it" 's/^set output "power_vs_fps.svg"/set output "power_vs_fps2.svg"/'
mutant "front style" "Pareto style" 's/\(\$P using 1:2 with points\) pt 7/\1 pt 4/'
mutant "no staircase" "without its staircase" 's/, \$ST using 1:2 with lines[^,]*notitle//'
mutant "bare labels" "does not name the keys" 's/^\([0-9.]* [0-9.]*\) "blocks=\([0-9]*\), \([0-9]*\) MHz, DDR \([0-9]*\) MT\/s"$/\1 "\2 \3 \4"/'
echo "ok: every check fails on its mutated script"
