# Zynq-7020 (Zedboard, PYNQ-Z1): Xilinx DS190 Zynq-7000 overview, table 3.
name: xc7z020
lut: 53200
ff: 106400
bram36: 140
dsp: 220
lutram: 17400
