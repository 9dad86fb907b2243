# LUT / FF / DSP and power model of the PL design (SPEC 9, 11; issue 4).
#
# Read by platform/src/elab/resources.cpp (section `resources`) and
# platform/src/elab/power.cpp (section `power`). BRAM is NOT modelled here: it
# comes from the memories each block declares (SPEC 11 mapping).
#
# resources.<module>: a list of terms. Each term contributes
#     coefficient x <per>
# LUT, FF and DSP, where <per> is a quantity computed from the platform:
#   one                 1
#   census_comparators  2 (left, right) x (w*w - 1)        8-bit compares
#   census_bits         w*w - 1                             census code width
#   window_bits         2 x w*w x 8                         census window registers
#   cost_vector_bits    D x B                               one cost_row word (B = sgm.cost_bits, SPEC 8)
#   path_transition_bits  paths x B                         one transition unit per selected path (sgm.paths, SPEC 4)
#   cost_bits           B                                   width of L, the sum/clamp/argmin datapath
#   disp_bits           ceil(log2 D)                        d-loop counter / argmin index
#   addr_bits           ceil(log2 image.width)              column/row/pointer counters
#   masters             AXI masters into this SmartConnect (default design: remaps + blocks + VGA)
#   slaves              AXI-Lite slaves behind this M_AXI_GP decoder (remaps + blocks + VGA)
#   irq_sources         ap_done interrupts concatenated into IRQ_F2P
# basis: estimate    = typical figure for that structure in a 7-series fabric
#                      (6-input LUT + CARRY4, Vivado/Vitis HLS conventions),
#                      not taken from a synthesis report of this design;
#        calibration = the one term per resource fitted so that the DEFAULT
#                      design (5 SGM blocks, D=92, w=7, 640 wide, 2 remaps,
#                      VGA, infrastructure) lands on the paper's Table
#                      (LUT 37,070, FF 39,159, DSP 65). It absorbs what is not
#                      itemised (HLS FSM states, pipeline enables, port muxes).
# Default totals with these numbers: LUT 37,070  FF 39,160  DSP 65.
resources:
  sgm:   # one SGM_GreyCost block; the d-loop (II=1) reuses one datapath
    - {term: control, per: one, lut: 350, ff: 450, dsp: 0, basis: estimate,
       source: "HLS ap_ctrl_hs + s_axi_lite with 3 pointer args (inL, inR, outD): typical Vitis HLS s_axi_control"}
    - {term: m_axi_adapter, per: one, lut: 1100, ff: 1400, dsp: 0, basis: estimate,
       source: "one bundled HLS m_axi master (read + write channels, 32-bit data, burst/outstanding logic): typical Vitis HLS figure"}
    - {term: census_compare, per: census_comparators, lut: 4, ff: 1, dsp: 0, basis: estimate,
       source: "8-bit unsigned compare = 2 CARRY4 + ~4 LUT; one FF per census code bit"}
    - {term: census_window, per: window_bits, lut: 0, ff: 1, dsp: 0, basis: estimate,
       source: "w x w x 8-bit shift window per image in registers"}
    - {term: hamming_popcount, per: census_bits, lut: 2, ff: 2, dsp: 0, basis: estimate,
       source: "XOR + pipelined popcount tree: ~1 LUT6 per bit for XOR/first adder level, ~1 for the tree; 2 pipeline FF per bit"}
    - {term: cost_vector, per: cost_vector_bits, lut: 2, ff: 1.5, dsp: 0, basis: estimate,
       source: "D x B-bit cost_row word: entry-select muxes for L(d-1), L(d), L(d+1) and the write-back merge (~2 LUT/bit); read/write word registers"}
    # The aggregation datapath (600 LUT / 500 FF at the default, 4 paths x 8 bits) split by what it scales
    # with: one transition unit per selected path, the rest once. The d-loop reuses it (fixed per block in D).
    - {term: path_transitions, per: path_transition_bits, lut: 12, ff: 10, dsp: 0, basis: estimate,
       source: "per path: L(d+-1)+P1, M+P2 adds, 3-level min, - M(q), B bits wide (~12 LUT/bit incl. CARRY4; 10 pipeline FF/bit); default 4 x 8 bits: 384 LUT, 320 FF"}
    - {term: sum_clamp_argmin, per: cost_bits, lut: 27, ff: 22.5, dsp: 0, basis: estimate,
       source: "sum of the paths' T, >> 2, + C, clamp at 2^B-1, running min/argmin over d, B bits wide; default 8 bits: 216 LUT, 180 FF"}
    - {term: address_counters, per: addr_bits, lut: 12, ff: 12, dsp: 0, basis: estimate,
       source: "x, y and pointer-offset counters (~12 counters/adders bit-sliced over log2(width))"}
    - {term: disparity_counter, per: disp_bits, lut: 6, ff: 8, dsp: 0, basis: estimate,
       source: "d counter, argmin index, ring pointer over log2(D)"}
    - {term: address_products, per: one, lut: 0, ff: 0, dsp: 9, basis: estimate,
       source: "row x width products of the 3 pointers: 3 DSP48E1 per 32-bit product (HLS mapping)"}
    - {term: unitemised, per: one, lut: 932, ff: 214, dsp: 2, basis: calibration,
       source: "fitted to the paper's Table (LUT 37,070, FF 39,159, DSP 65) for the default design"}
  remap:   # one remap_hls (bilinear, OpenCV fixed-point maps)
    - {term: control, per: one, lut: 300, ff: 400, dsp: 0, basis: estimate,
       source: "HLS ap_ctrl_hs + s_axi_lite with 3 pointer args (map_data, pin, pout)"}
    - {term: m_axi_adapter, per: one, lut: 1100, ff: 1400, dsp: 0, basis: estimate,
       source: "one bundled HLS m_axi master, as for SGM"}
    - {term: bilinear_datapath, per: one, lut: 400, ff: 500, dsp: 4, basis: estimate,
       source: "4-tap interpolation with 5-bit weights (INTER_BITS): 4 weight x pixel products in DSP48E1, sum/round in LUTs"}
    - {term: source_address, per: one, lut: 0, ff: 0, dsp: 1, basis: estimate,
       source: "y x width product for the source pixel (operands < 18 bits: 1 DSP48E1)"}
    - {term: address_counters, per: addr_bits, lut: 10, ff: 10, dsp: 0, basis: estimate,
       source: "x, y, row pointers over log2(width)"}
  vga:   # vga_scanout (project-defined, SPEC 8)
    - {term: control, per: one, lut: 200, ff: 250, dsp: 0, basis: estimate,
       source: "AXI-Lite registers (base, enable, status)"}
    - {term: m_axi_read, per: one, lut: 600, ff: 800, dsp: 0, basis: estimate,
       source: "read-only AXI master with burst FIFO control, clock-domain crossing to the pixel clock"}
    - {term: timing_counters, per: addr_bits, lut: 8, ff: 8, dsp: 0, basis: estimate,
       source: "h/v counters (800 x 525 total) and sync generation"}
    - {term: pixel_pipeline, per: one, lut: 150, ff: 150, dsp: 0, basis: estimate,
       source: "gain shift, grey/jet colour map, RGB444 output registers"}
  median:   # one median_filter (models/median: disparity median after the SGM blocks, II=1)
    - {term: control, per: one, lut: 250, ff: 350, dsp: 0, basis: estimate,
       source: "HLS ap_ctrl_hs + s_axi_lite with 2 pointer args (pin, pout)"}
    - {term: m_axi_adapter, per: one, lut: 1100, ff: 1400, dsp: 0, basis: estimate,
       source: "one bundled HLS m_axi master, as for SGM"}
    - {term: compare_exchange, per: compare_exchanges, lut: 12, ff: 16, dsp: 0, basis: estimate,
       source: "8-bit compare (2 CARRY4 + ~4 LUT) + two 8-bit min/max muxes (8 LUT), registered (II=1 pipeline)"}
    - {term: window_registers, per: window_pixels, lut: 0, ff: 8, dsp: 0, basis: estimate,
       source: "the window's pixels shifted in from the line buffers, 8 bits each"}
    - {term: address_counters, per: addr_bits, lut: 10, ff: 10, dsp: 0, basis: estimate,
       source: "x, y, row pointers over log2(width)"}
  smartconnect:   # one AXI SmartConnect per PL interconnect: N masters -> one PS7 slave port
    - {term: core, per: one, lut: 300, ff: 400, dsp: 0, basis: estimate,
       source: "SmartConnect switchboard/arbiter base (PG247-style figure)"}
    - {term: slave_interface, per: masters, lut: 550, ff: 750, dsp: 0, basis: estimate,
       source: "per SI: register slices, ID/width conversion, FIFOs in registers (PG247-style figure)"}
    - {term: master_interface, per: one, lut: 800, ff: 1000, dsp: 0, basis: estimate,
       source: "one MI to the 64-bit HP0 port incl. AXI4 -> AXI3 conversion"}
  gp0_interconnect:   # M_AXI_GP0 -> AXI-Lite slaves (ps7_0_axi_periph)
    - {term: protocol_converter, per: one, lut: 700, ff: 900, dsp: 0, basis: estimate,
       source: "AXI3 -> AXI4-Lite protocol converter + crossbar core"}
    - {term: per_slave, per: slaves, lut: 60, ff: 80, dsp: 0, basis: estimate,
       source: "crossbar decode and response mux per AXI-Lite slave"}
  ps7_glue:
    - {term: glue, per: one, lut: 60, ff: 0, dsp: 0, basis: estimate,
       source: "processing_system7 wrapper: a few LUTs of tie-offs (the PS itself is hard logic)"}
  reset_irq:
    - {term: proc_sys_reset, per: one, lut: 20, ff: 40, dsp: 0, basis: estimate,
       source: "proc_sys_reset (PG164: ~20 LUT, ~40 FF); xlconcat is wiring only"}

# Power (platform/src/elab/power.cpp). PL static comes from the device file
# (platform/devices/<device>.yml: static_w). Dynamic power of a module:
#   P = f_MHz x (LUT c_lut + FF c_ff + BRAM36 c_bram + DSP c_dsp)
#         x (idle + (1 - idle) x activity)
# with activity = the block's busy fraction at the design's frame rate (its busy
# time per run x runs per second: platform/src/elab/throughput.h), f its clock
# (FCLK0, or the VGA pixel clock for vga_scanout).
power:
  # uW per resource per MHz at full activity (block busy 100 %, ~12.5 %
  # internal toggle rate, incl. local routing and clock load). Starting points
  # were XPE-style typical 7-series figures (LUT 0.075, FF 0.035, RAMB36 14,
  # DSP48E1 3.0); CALIBRATION: all four were scaled by ONE factor, 1.156, so
  # the default design in steady state (`stereo-vp run`: the SGM blocks busy
  # 97-100 % of each frame period, the remaps 26 %) gives the paper's PL 0.72 W.
  # (Until issue 21 the factor was 1.43, fitted to the busy fraction of the
  # whole 3-frame simulation, start-up included: 71-73 % for the SGM blocks.
  # The board measured a running design, so the steady state is what to fit.)
  lut_uw_per_mhz: 0.0867    # calibrated (XPE-typical 0.075 x 1.156)
  ff_uw_per_mhz: 0.0405     # calibrated (XPE-typical 0.035 x 1.156, incl. clock load)
  bram36_uw_per_mhz: 16.18  # calibrated (XPE-typical ~1.4 mW per RAMB36 at 100 MHz x 1.156)
  dsp_uw_per_mhz: 3.47      # calibrated (XPE-typical ~0.3 mW per DSP48E1 at 100 MHz x 1.156)
  idle: 0.25                # estimate: clock tree and enables keep toggling while a block waits
  # PS side (hard logic, the same in every Zynq-7000)
  ps_static_w: 0.405        # CALIBRATION of the PS level: PS7 static, PLLs, Vccpaux/Vccpint leakage,
                            # set so the default run gives the paper's ARM + camera 1.68 W (XPE-style PS7 static ~0.3-0.45 W)
  cpu_mw_per_mhz: 0.90      # estimate: dual Cortex-A9 + L2/SCU/OCM clocked (XPE ~0.6 W at 667 MHz fully active)
  cpu_idle: 0.40            # estimate: WFI power / active (only the cores' clocks gate; L2, SCU, interconnect run)
  ddr_w_per_dq_bit: 0.012   # estimate: DDR3 IO termination + DRAM background per DQ bit (32-bit: 0.38 W)
  ddr_nj_per_byte: 0.6      # estimate: DDR3 read/write energy incl. IO and DRAM core (~75 pJ/bit)
