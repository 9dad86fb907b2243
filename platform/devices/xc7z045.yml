# Zynq-7045 (ZC706): Xilinx DS190 Zynq-7000 overview, table 3.
name: xc7z045
lut: 218600
ff: 437200
bram36: 545
dsp: 900
lutram: 70400
# PL static power, typical process, 25 C junction (XPE-style estimate for the
# Kintex-class fabric of the 7Z045, ~4x the 7Z020's cells; ~0.25-0.35 W).
static_w: 0.30
