# The paper's board: Zedboard (XC7Z020), 5 SGM blocks, D=92, 640x480,
# FCLK0 100 MHz, DDR3-1066 on a 32-bit bus. Every key is documented in
# `stereo-vp keys` / platform/src/elab/platform_config.cpp; `--set` overrides any.
platform:
  name: zedboard
  device: xc7z020
image:
  width: 640
  height: 480
ps:
  cpu_mhz: 667
  gp_read_ns: 200        # published CPU register read over GP0
  gp_write_ns: 60        # published posted write
pl:
  clock_mhz: 100         # FCLK0
ddr:
  bus_bits: 32           # Zedboard: 32-bit DDR3
  mt_s: 1066             # DDR3-1066: 4,264 MB/s peak
  read_latency_ns: 200
  write_latency_ns: 80
  load_latency_ns: 0     # CPU load adds up to ~650 ns (~85 PL cycles total)
  burst_efficiency: 0.9
  single_efficiency: 0.75
# --- structure (issue 8): the block design as data ---
ps7:
  m_axi_gp0: {enable: true}   # IP registers at 0x40000000-0x7FFFFFFF
  m_axi_gp1: {enable: false}
  s_axi_hp0: {data_bits: 64}  # the one HP port the design uses
interconnects:
  smartconnect:               # AXI SmartConnect: every PL master -> S_AXI_HP0
    drives: S_AXI_HP0
    data_bits: 64
    latency_cycles: 12        # request + response pipeline (estimate)
pipelines:
  count: 1                    # one pipeline: the remaps and the SGM blocks share each frame
remap:
  count: 2
  base: 0x43C00000       # remap_hls_0; remap_hls_1 at +stride
  stride: 0x10000
  master: smartconnect
  irq: auto              # next free IRQ_F2P lines: [0], [1]
  cycles_per_pixel: 8
sgm:
  blocks: 5
  base: 0x43C20000       # SGM_GreyCost_0..4
  stride: 0x10000
  master: smartconnect
  irq: auto              # after the remaps: IRQ_F2P[2..6] (from [0] without remaps)
  disparities: 92
  window: 7
  p1: 8
  p2: 96
  pipeline_depth: 20
  pixel_overhead: 5      # calibrated: see models/sgm/sgm_timing.h
vga:
  base: 0                # 0 = next free slot after the SGM blocks (0x43C70000)
  master: smartconnect
  colour: false
  gain: 32
camera:
  mode: raw              # ELP/ZED camera: raw frames, rectified by the remaps
  fps: 30
  power_w: 0.6           # USB camera draw, constant in the power model (estimate)
  base: 0xE0002000
firmware:
  frames: 3
  buffering: double
  wait: irq
  buffer_base: 0x10000000
