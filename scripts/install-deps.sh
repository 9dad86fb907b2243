#!/usr/bin/env bash
# Installs the Debian packages stereo-vp builds against, when any is missing.
# Only Debian's own packages are used; nothing is downloaded at build time.
#   scripts/install-deps.sh               what `make run` / `make test` need
#   scripts/install-deps.sh --sanitizers  also clang 14 with its sanitizer runtimes
#                                         and libFuzzer (`make sanitize`, `make fuzz`)
set -euo pipefail
PKGS=(build-essential cmake ninja-build pkg-config libsystemc-dev libopencv-dev libyaml-cpp-dev
      nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev gnuplot-nox libssl-dev libxml2-dev
      libhwy-dev g++-aarch64-linux-gnu parallel libpagmo-dev
      libkainjow-mustache-dev  # the report page's templates (apps/report/templates/)
      munge slurmctld slurmd slurm-client  # sweep --slurm and its test (a one-node Slurm started by the test)
      python3-dev pybind11-dev python3-numpy python3-opencv python3-cffi  # the stereo_vp Python module (cffi: stereo_vp.pynq's Xlnk pointers) and its tests
      chromium  # tests/report/browser.sh: the report page in a real browser (headless)
      help2man)  # the man page from --help (make deb, cmake/Install.cmake)
if [ "${1:-}" = "--sanitizers" ]; then
  PKGS+=(clang-14 libclang-rt-14-dev libfuzzer-14-dev)
fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
