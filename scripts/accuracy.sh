#!/usr/bin/env bash
# `make accuracy`: the paper's Middlebury accuracy table under the protocol that
# fits it best, with the protocol search (`stereo-vp accuracy`). Prints Markdown
# and writes out/accuracy.md. Extra arguments go to `stereo-vp accuracy`
# (e.g. --shared DIR, --sgbm-block 7, --json).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${BUILD:-build}"
bin="$BUILD/stereo-vp"
if [[ ! -x "$bin" ]]; then
  echo "accuracy: $bin not found; build first (make build)" >&2
  exit 1
fi
mkdir -p out
exec "$bin" accuracy --out out/accuracy.md "$@"
