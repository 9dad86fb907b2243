#!/usr/bin/env bash
# The architecture experiments of docs/architectures.md (issue 8): each design
# is the shipped platform file plus --set lines (topology keys: README "The
# SoC's structure is data"), simulated with `stereo-vp run`; the table
# (docs/architectures/results.md) is made from each run's report.json.
#   scripts/architectures.sh [BUILD_DIR]     (default build/; ~10 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}
OUT=docs/architectures
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
rows=()

# design NAME PLATFORM FRAMES -- SETS...
design() {
  local name=$1 plat=$2 frames=$3; shift 4
  local args=()
  for s in "$@"; do args+=(--set "$s"); done
  echo "== $name" >&2
  "$B/stereo-vp" run --platform "platform/$plat.yml" --frames "$frames" "${args[@]}" --json --out "$WORK/$name" > "$WORK/$name.json"
  rows+=("$name|$plat|$frames|$*")
}

# one HP port per pipeline (HP0..HP3), one SmartConnect each (the file's own `smartconnect` on HP0)
P4=(interconnects.sc1.drives=S_AXI_HP1 interconnects.sc2.drives=S_AXI_HP2 interconnects.sc3.drives=S_AXI_HP3
    remap.master=smartconnect+sc1+sc2+sc3 remap.spread=pipeline
    sgm.master=smartconnect+sc1+sc2+sc3 sgm.spread=pipeline sgm.base=0x43D00000 firmware.wait=poll)
P2=(interconnects.sc2.drives=S_AXI_HP2 remap.master=smartconnect+sc2 remap.spread=pipeline
    sgm.master=smartconnect+sc2 sgm.spread=pipeline sgm.base=0x43C40000 firmware.wait=poll)

# --- Zedboard (XC7Z020): the paper's design and the same moves
design zed-paper          zedboard 8 --
design zed-remaps-hp1     zedboard 8 -- interconnects.sc_remap.drives=S_AXI_HP1 remap.master=sc_remap
design zed-sgm-hp0-hp2    zedboard 8 -- interconnects.sc_b.drives=S_AXI_HP2 sgm.master=smartconnect+sc_b
design zed-ddr-half-rate  zedboard 8 -- ddr.mt_s=533
design zed-ddr-latency-2x zedboard 8 -- ddr.read_latency_ns=400
design zed-ddr-latency-half zedboard 8 -- ddr.read_latency_ns=100
design zed-4-blocks        zedboard 8 -- sgm.blocks=4
design zed-4-blocks-2-remap-pairs zedboard 8 -- sgm.blocks=4 remap.count=4 sgm.base=0x43C40000
design zed-2-pipelines-2-blocks zedboard 24 -- pipelines.count=2 sgm.blocks=2 "${P2[@]}"

# --- ZC706 (XC7Z045): the paper's "replicate four times" and the steps towards it
design zc-21-cam30        zc706 12 -- sgm.blocks=21 firmware.wait=poll
design zc-21-cam120       zc706 12 -- sgm.blocks=21 firmware.wait=poll camera.fps=120
design zc-21-remaps-hp1   zc706 12 -- sgm.blocks=21 firmware.wait=poll camera.fps=120 \
  interconnects.sc_remap.drives=S_AXI_HP1 remap.master=sc_remap
design zc-21-remaps-hp1-sgm-hp0-hp2 zc706 12 -- sgm.blocks=21 firmware.wait=poll camera.fps=120 \
  interconnects.sc_remap.drives=S_AXI_HP1 remap.master=sc_remap interconnects.sc_b.drives=S_AXI_HP2 sgm.master=smartconnect+sc_b
design zc-20-2-remap-pairs zc706 12 -- sgm.blocks=20 remap.count=4 sgm.base=0x43C40000 firmware.wait=poll camera.fps=120 \
  interconnects.sc_remap.drives=S_AXI_HP1 remap.master=sc_remap
design zc-5-blocks-cam60   zc706 12 -- camera.fps=60
design zc-2-pipelines-cam60 zc706 48 -- pipelines.count=2 sgm.blocks=5 camera.fps=60 "${P2[@]}"
design zc-3-pipelines-cam60 zc706 48 -- pipelines.count=3 sgm.blocks=5 camera.fps=60 "${P4[@]}"
design zc-4-pipelines-cam60 zc706 48 -- pipelines.count=4 sgm.blocks=5 camera.fps=60 "${P4[@]}"
design zc-4-pipelines-cam120 zc706 48 -- pipelines.count=4 sgm.blocks=5 camera.fps=120 "${P4[@]}"

mkdir -p "$OUT"
cat > "$WORK/table.py" <<'PYEOF'
import json, sys
work = sys.argv[1]
print("| design | board | frames | fps | fps per pipeline x N | latency min/mean/max ms | SGM busy % | SGM cyc/px | remap cyc/px | busiest HP port % | DDR MB/s (busy %) | BRAM36 | LUT | W |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for line in sys.stdin:
    name, plat, frames, sets = line.rstrip("\n").split("|", 3)
    r = json.load(open(f"{work}/{name}.json"))
    sgm = [b for b in r["blocks"] if "SGM" in b["name"]]
    rem = [b for b in r["blocks"] if "remap" in b["name"]]
    hp = [p for p in r["ports"] if p["name"].startswith("ddr/S_AXI_HP")]
    busiest = max(hp, key=lambda p: p["utilisation_pct"]) if hp else None
    lat = r["latency_ms"]
    # the report's fps spans the first to the last completed frame; with N
    # pipelines the first N complete closer together than in steady state, so
    # each pipeline's own rate (frames dealt in turn: index % N) is summed too
    n = int(r["config"].get("pipelines.count", "1"))
    fd = r["frame_detail"]
    steady = 0.0
    for p in range(n):
        t = [f["done_ms"] for f in fd if f["index"] % n == p]
        if len(t) >= 2:
            steady += (len(t) - 1) / ((t[-1] - t[0]) / 1e3)
    avg = lambda xs, k: sum(x[k] for x in xs) / len(xs) if xs else float("nan")
    print(f"| {name} | {plat} | {frames} | {r['fps']:.2f} | {steady:.2f} | {lat['min']:.0f} / {lat['mean']:.0f} / {lat['max']:.0f} | "
          f"{avg(sgm, 'busy_pct'):.0f} | {avg(sgm, 'cycles_per_pixel'):.0f} | {avg(rem, 'cycles_per_pixel'):.1f} | "
          f"{busiest['name'][4:] + ' ' + format(busiest['utilisation_pct'], '.0f') if busiest else '-'} | "
          f"{r['ddr']['mb_s']:.0f} ({r['ddr']['utilisation_pct']:.0f}) | {r['resources']['bram36']:g} | "
          f"{r['resources']['lut']:.0f} | {r['power_w']['total']:.2f} |")
print()
print("The --set lines of each design (on top of platform/<board>.yml):")
print()
PYEOF
printf '%s\n' "${rows[@]}" | "$PY" "$WORK/table.py" "$WORK" > "$OUT/results.md"
printf '%s\n' "${rows[@]}" | sed 's/^\([^|]*\)|\([^|]*\)|\([^|]*\)|\(.*\)$/- `\1` (\2): `\4`/; s/: ``$/: (none: the shipped file)/' >> "$OUT/results.md"
echo "wrote $OUT/results.md" >&2
