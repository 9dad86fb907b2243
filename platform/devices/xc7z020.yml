# Zynq-7020 (Zedboard, PYNQ-Z1): Xilinx DS190 Zynq-7000 overview, table 3.
name: xc7z020
lut: 53200
ff: 106400
bram36: 140
dsp: 220
lutram: 17400
# PL static power, typical process, 25 C junction (XPE-style estimate for the
# Artix-class fabric of the 7Z020; ~0.1-0.15 W). Used by platform/src/elab/power.cpp.
static_w: 0.12
# PS7 (UG585): the AXI slave ports PL masters can reach DDR through, and the
# PL-to-PS interrupt lines (IRQ_F2P[15:0]).
ps7_ports: [S_AXI_HP0, S_AXI_HP1, S_AXI_HP2, S_AXI_HP3, S_AXI_ACP]
irq_f2p: 16
