#!/usr/bin/env bash
# The README's task table (issue 22 item 4): every command in its "one command" column is run
# here as written, from a scratch folder laid out like the source tree (build/, platform/,
# traces/), in the table's order, and must exit 0; so the landing page cannot drift from the
# tool. Skipped, each with its reason printed: commands that need a Slurm cluster (the same
# sweep --slurm runs in tests/sweep/slurm.sh against a one-node cluster), a user's PYNQ
# script (tests/python: the authors' scripts) and make targets (CI runs them).
# Commands that read the shared reference data (agreement) are skipped when it is absent, as
# every test that reads it is.
#   tests/docs/readme_tasks.sh BUILD_DIR SOURCE_DIR [SHARED_DIR]
set -uo pipefail
B=$(cd "$1" && pwd)
S=$(cd "$2" && pwd)
SHARED=${3:-}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$T" || exit 1
ln -s "$B" build && ln -s "$S/platform" platform && ln -s "$S/traces" traces
export PATH=/usr/bin:$PATH PYTHONPATH=$B/python PYTHONDONTWRITEBYTECODE=1
# the table's placeholders: an image pair (the built-in scene's camera frames) and nothing else
build/stereo-vp run --frames 1 --set camera.mode=rectified --out seed > /dev/null 2> seed.err || fail "seed run: $(cat seed.err)"
cp seed/camera_left_0000.png L.png && cp seed/camera_right_0000.png R.png
# the second column of every table row whose first cell is a task: `command`
python3 - "$S/README.md" > cmds.txt << 'PY' || fail "README.md: no task table"
import re, sys
rows, in_table = [], False
for line in open(sys.argv[1]):
    if line.startswith("| task | one command |"):
        in_table = True
        continue
    if in_table:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 2 and cells[1].startswith("`"):
            rows.append(cells[1].strip("`"))
assert len(rows) >= 10, rows
print("\n".join(rows))
PY
n=0 ran=0
while IFS= read -r cmd; do
    n=$((n + 1))
    case $cmd in
        *--slurm*) echo "skip: $cmd   (needs a Slurm cluster: tests/sweep/slurm.sh runs it on one)"; continue ;;
        *SCRIPT.py*) echo "skip: $cmd   (a user's script: tests/python runs the authors' PYNQ scripts)"; continue ;;
        make\ *) echo "skip: $cmd   (a make target: CI runs it)"; continue ;;
        *agreement*)
            if [ -z "$SHARED" ] || [ ! -d "$SHARED/reference/fpga" ]; then
                echo "skip: $cmd   (no shared reference data at '$SHARED')"; continue
            fi ;;
    esac
    bash -c "$cmd" > "out.$n" 2> "err.$n" || fail "README task command exited $?: $cmd: $(tail -3 "err.$n")"
    ran=$((ran + 1))
    echo "ok: $cmd"
done < cmds.txt
[ "$ran" -ge 10 ] || fail "only $ran of the table's $n commands ran"
echo "ok: $ran of the README's $n task commands ran as written"
