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
# PS7 (UG585): the AXI slave ports PL masters can reach DDR through, and the
# PL-to-PS interrupt lines (IRQ_F2P[15:0]).
ps7_ports: [S_AXI_HP0, S_AXI_HP1, S_AXI_HP2, S_AXI_HP3, S_AXI_ACP]
irq_f2p: 16
