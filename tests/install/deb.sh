#!/usr/bin/env bash
# The Debian package (issue 24 item 1), built by CPack from this build tree, unpacked with
# dpkg-deb -x into a temporary root (never installed) and run from there, from another folder:
# the tool finds its platform and device files under ROOT/usr/share/stereo-vp, Debian's
# python3 imports the module from ROOT/usr/lib/python3/dist-packages and its run() starts
# ROOT/usr/bin/stereo-vp. Everything is in ROOT, removed at the end.
#   deb.sh BUILD_DIR PYTHON3
set -euo pipefail
build=$1 py=$2
root=$(mktemp -d "${TMPDIR:-/tmp}/svp_deb.XXXXXX")
trap 'rm -rf "$root"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. the package, staged and written inside ROOT (cpack -B), nothing in the build tree
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$root/pkg" > "$root/cpack.log" 2>&1 \
  || { cat "$root/cpack.log" >&2; fail "cpack -G DEB"; }
debs=("$root"/pkg/stereo-vp_*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || fail "no single stereo-vp_*.deb in $root/pkg: $(ls "$root/pkg")"
deb=${debs[0]}
[ "$(dpkg-deb -f "$deb" Package)" = stereo-vp ] || fail "Package is not stereo-vp"
depends=$(dpkg-deb -f "$deb" Depends)
for d in libsystemc python3-numpy 'python3 (>='; do
  case "$depends" in *"$d"*) ;; *) fail "Depends has no $d: $depends";; esac
done
dpkg-deb -c "$deb" | awk '{print $6}' > "$root/contents"
for f in ./usr/bin/stereo-vp ./usr/share/stereo-vp/zedboard.yml ./usr/share/stereo-vp/zc706.yml \
         ./usr/share/stereo-vp/devices/xc7z020.yml ./usr/share/stereo-vp/devices/resource_model.yml \
         ./usr/share/stereo-vp/profiles/board.yml ./usr/share/man/man1/stereo-vp.1.gz \
         ./usr/lib/python3/dist-packages/stereo_vp/__init__.py ./usr/lib/python3/dist-packages/stereo_vp/__init__.pyi \
         ./usr/lib/python3/dist-packages/stereo_vp/_build.py ./usr/lib/python3/dist-packages/stereo_vp/pynq/__init__.py; do
  grep -qxF "$f" "$root/contents" || fail "the package has no $f"
done
grep -q '^\./usr/lib/python3/dist-packages/stereo_vp/_core\..*\.so$' "$root/contents" || fail "the package has no _core*.so"
video=$(grep '/libsvp_video\.so$' "$root/contents") || fail "the package has no libsvp_video.so"
if grep -q "$(cd "$build" && pwd)" "$root/contents"; then fail "the package holds build-tree paths"; fi

# 2. unpacked into ROOT/root, run from another folder
dpkg-deb -x "$deb" "$root/root"
usr=$root/root/usr
mkdir "$root/elsewhere"
cd "$root/elsewhere"
unset STEREO_VP_EXE SVP_SHARED_DIR
gzip -dc "$usr/share/man/man1/stereo-vp.1.gz" | grep -q '^\.TH STEREO-VP "1"' || fail "the man page has no .TH STEREO-VP 1"
gzip -dc "$usr/share/man/man1/stereo-vp.1.gz" | grep -q 'run' || fail "the man page does not name run"
"$usr/bin/stereo-vp" run --frames 1 --set image.width=320 --set image.height=240 --json --out "$root/out" \
  > "$root/run.json" 2> "$root/run.err" || { cat "$root/run.err" >&2; fail "stereo-vp run"; }
"$py" - "$root/run.json" "$usr/share/stereo-vp/zedboard.yml" <<'PY' || fail "stereo-vp run --json"
import json, sys
text = open(sys.argv[1]).read()
report = json.loads(text)  # exactly one document: json.loads refuses anything after it
assert report["config_source"] == sys.argv[2], report["config_source"]
assert report["frames"] == 1 and report["fps"] > 0, (report["frames"], report["fps"])
assert report["resources"]["device"] == "xc7z020"
PY
[ -f "$root/out/report.json" ] && [ -f "$root/out/disparity_0000.png" ] || fail "run --out wrote no report.json / disparity_0000.png"
"$usr/bin/stereo-vp" run --frames 1 --platform "$usr/share/stereo-vp/zc706.yml" --set image.width=320 --set image.height=240 \
  --json > "$root/zc706.json" 2> "$root/run.err" || { cat "$root/run.err" >&2; fail "stereo-vp run --platform zc706.yml"; }
# the reference data is not installed: accuracy says how to give it, in one line
if "$usr/bin/stereo-vp" accuracy > "$root/acc.out" 2> "$root/acc.err"; then fail "accuracy without --shared exited 0"; fi
grep -q 'pass --shared DIR or set SVP_SHARED_DIR' "$root/acc.err" || fail "accuracy without --shared: $(cat "$root/acc.err")"

# the video input module it loads (run --video) is ROOT's (the file is empty: the run then fails)
: > "$root/empty.avi"
LD_DEBUG=files "$usr/bin/stereo-vp" run --video "$root/empty.avi" --frames 1 > /dev/null 2> "$root/video.err" || true
video=$root/root/${video#./}
grep -qF "file=$video [0];  dynamically loaded by $usr/bin/stereo-vp" "$root/video.err" \
  || fail "run --video did not load $video: $(grep svp_video "$root/video.err" | head -3)"

# 3. Debian's python3 imports the unpacked module, and its run() starts the unpacked tool
PYTHONPATH="$usr/lib/python3/dist-packages" PYTHONDONTWRITEBYTECODE=1 "$py" - "$usr" <<'PY' || fail "python3 -c 'import stereo_vp'"
import json, os, sys
import numpy as np
import stereo_vp
usr = sys.argv[1]
assert stereo_vp.__file__.startswith(usr + "/lib/python3/dist-packages/stereo_vp/"), stereo_vp.__file__
assert stereo_vp.executable() == usr + "/bin/stereo-vp", stereo_vp.executable()
report = stereo_vp.run(frames=1, set={"image.width": 320, "image.height": 240})
assert report["config_source"] == usr + "/share/stereo-vp/zedboard.yml", report["config_source"]
assert report["frames"] == 1 and report["fps"] > 0
rng = np.random.RandomState(1)
left = rng.randint(0, 256, (40, 80)).astype(np.uint8)
right = np.roll(left, -6, axis=1)
d = stereo_vp.match(left, right, disparities=16, window=5)
assert d.dtype == np.uint8 and d.shape == left.shape
d16 = stereo_vp.StereoMGM_create(numDisparities=16, blockSize=5).compute(left, right)
assert np.array_equal(d16, np.where(d == 0, -16, d.astype(np.int16) * 16))
PY

# 4. the files it read are the unpacked ones: a device file gone from ROOT is named as missing there
rm "$usr/share/stereo-vp/devices/xc7z020.yml"
if "$usr/bin/stereo-vp" run --frames 1 --set image.width=320 --set image.height=240 > /dev/null 2> "$root/run.err"; then
  fail "run without ROOT's xc7z020.yml exited 0 (it read another copy)"
fi
grep -qF "$usr/share/stereo-vp/devices/xc7z020.yml" "$root/run.err" || fail "run without ROOT's device file: $(cat "$root/run.err")"
echo "deb: $(basename "$deb") built, unpacked into a temporary root and run from there (tool, man page, python3 module)"
