#!/usr/bin/env bash
# `make accuracy`: the paper's Middlebury accuracy table (golden model vs the
# paper vs OpenCV StereoSGBM). Prints Markdown and writes out/accuracy.md.
# Extra arguments go to svp-accuracy (e.g. --shared DIR, --sgbm-block 7).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${BUILD:-build}"
bin="$BUILD/svp-accuracy"
if [[ ! -x "$bin" ]]; then
  echo "accuracy: $bin not found; build first (make build, or cmake --build $BUILD --target svp-accuracy)" >&2
  exit 1
fi
mkdir -p out
exec "$bin" --out out/accuracy.md "$@"
