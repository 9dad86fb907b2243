#!/usr/bin/env bash
# Lays out a folder like the authors' board's /home/xilinx (temburuyk/sgm_pynq_ver) from the shared
# reference data, for `python3 -m stereo_vp.pynq --board-root DIR`:
#   DIR/sgm_pynq_ver/census_mgm_multi_bit/design_1.bit   (empty: PYNQ needs the file, the platform reads the .hwh)
#   DIR/sgm_pynq_ver/census_mgm_multi_bit/design_1.hwh   (reference/board/pynq-z1-5sections.hwh)
#   DIR/sgm_pynq_ver/elp_capture/elp640_{left,right}_rmap.bin
#   DIR/sgm_pynq_ver/test_images/teddy_{left,right}.ppm
#   DIR/sgm_pynq_ver/test_images/elp_{left,right}.png   (raw ELP camera frames the board's remaps read: capture 52fe7f8)
# usage: make_board_root.sh SHARED_DIR DIR
set -euo pipefail
SHARED=${1:?usage: make_board_root.sh SHARED_DIR DIR}
DIR=${2:?usage: make_board_root.sh SHARED_DIR DIR}
REF=$SHARED/reference
[ -f "$REF/board/pynq-z1-5sections.hwh" ] || { echo "make_board_root.sh: $REF/board/pynq-z1-5sections.hwh not found" >&2; exit 2; }
V=$DIR/sgm_pynq_ver
mkdir -p "$V/census_mgm_multi_bit" "$V/elp_capture" "$V/test_images"
: > "$V/census_mgm_multi_bit/design_1.bit"
cp "$REF/board/pynq-z1-5sections.hwh" "$V/census_mgm_multi_bit/design_1.hwh"
cp "$REF/board/elp640_left_rmap.bin" "$REF/board/elp640_right_rmap.bin" "$V/elp_capture/"
cp "$REF/fpga/inputs/teddy_left.ppm" "$REF/fpga/inputs/teddy_right.ppm" "$V/test_images/"
cp "$REF/fpga/remap/52fe7f8_raw_iml.png" "$V/test_images/elp_left.png"
cp "$REF/fpga/remap/52fe7f8_raw_imr.png" "$V/test_images/elp_right.png"
echo "board root: $DIR"
