# Zynq-7045 (ZC706): Xilinx DS190 Zynq-7000 overview, table 3.
name: xc7z045
lut: 218600
ff: 437200
bram36: 545
dsp: 900
lutram: 70400
