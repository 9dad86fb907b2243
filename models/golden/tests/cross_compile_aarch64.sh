#!/bin/sh
# The SIMD kernel for ARM64: compiles models/golden/src/sgm_kernel.cpp (no
# OpenCV in it) with the aarch64 cross compiler and checks that the object is
# AArch64 code holding the NEON target's kernel. Compile only: the machine has
# no aarch64 libhwy/OpenCV to link or run against.
#   cross_compile_aarch64.sh CXX GOLDEN_DIR OUT_DIR
# Exit 77 (CTest: skipped) when the cross compiler is absent.
CXX=$1
GOLDEN=$2
OUT=$3
if [ -z "$CXX" ] || ! command -v "$CXX" >/dev/null 2>&1; then
    echo "SKIP: no aarch64 cross compiler (aarch64-linux-gnu-g++; Debian package g++-aarch64-linux-gnu)"
    exit 77
fi
mkdir -p "$OUT" || exit 1
OBJ="$OUT/sgm_kernel_aarch64.o"
rm -f "$OBJ"
"$CXX" -std=c++17 -O2 -Wall -Wextra -I "$GOLDEN/include" -I "$GOLDEN" -c "$GOLDEN/src/sgm_kernel.cpp" -o "$OBJ" || exit 1
NM=$(echo "$CXX" | sed 's/g++$/nm/')
READELF=$(echo "$CXX" | sed 's/g++$/readelf/')
"$READELF" -h "$OBJ" | grep -q "AArch64" || { echo "FAIL: $OBJ is not AArch64 code"; exit 1; }
for f in AggregateRows CensusRows; do
    "$NM" -C "$OBJ" | grep -q "N_NEON::$f" || { echo "FAIL: no NEON $f in $OBJ"; exit 1; }
done
echo "OK: $OBJ is AArch64 with the NEON kernel ($("$NM" -C "$OBJ" | grep -o 'N_[A-Z0-9_]*::AggregateRows(' | sed 's/::.*//' | sort -u | tr '\n' ' '))"
