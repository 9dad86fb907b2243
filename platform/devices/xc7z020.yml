# Zynq-7020 (Zedboard, PYNQ-Z1): Xilinx DS190 Zynq-7000 overview, table 3.
name: xc7z020
lut: 53200
ff: 106400
bram36: 140
dsp: 220
lutram: 17400
# PL static power, typical process, 25 C junction (XPE-style estimate for the
# Artix-class fabric of the 7Z020; ~0.1-0.15 W). Used by platform/src/power.cpp.
static_w: 0.12
