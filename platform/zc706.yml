# Xilinx ZC706 evaluation board (XC7Z045-2FFG900C): the paper's extrapolation
# target ("replicate the hardware four times to use all the BRAM", ~40 fps).
# Sources: UG954 (ZC706 Evaluation Board User Guide): PS-side DDR3 is 1 GB of
#   component memory (4 x 256M x 8 devices) on a 32-bit bus at DDR3-1066
#   (533 MHz); the 1 GB SODIMM is on the PL side and not used here.
#   DS190 (Zynq-7000 overview): XC7Z045 capacities (platform/devices/xc7z045.yml).
#   DS191 (Zynq-7000 data sheet, -2 speed grade): Cortex-A9 up to 800 MHz; the
#   Vivado ZC706 board preset runs the CPU at 800 MHz (667 on the -1 Zedboard).
# Same accelerator design and FCLK0 (100 MHz) as the Zedboard build; the VGA
# scanout is kept (the ZC706 has HDMI, not VGA: a stand-in for the display path).
# More than 14 SGM blocks (+2 remap interrupts > 16 IRQ_F2P) needs firmware.wait=poll.
platform:
  name: zc706
  device: xc7z045
image:
  width: 640
  height: 480
ps:
  cpu_mhz: 800           # XC7Z045-2 (DS191), ZC706 preset
  gp_read_ns: 200
  gp_write_ns: 60
pl:
  clock_mhz: 100         # FCLK0, as on the Zedboard
ddr:
  bus_bits: 32           # UG954: PS DDR3 component memory, 32-bit
  mt_s: 1066             # DDR3-1066: 4,264 MB/s peak
  read_latency_ns: 200
  write_latency_ns: 80
  load_latency_ns: 0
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
  base: 0x43C00000
  stride: 0x10000
  master: smartconnect
  irq: auto              # IRQ_F2P[0], [1] (firmware.wait=irq)
  cycles_per_pixel: 8
sgm:
  blocks: 5
  base: 0x43C20000
  stride: 0x10000
  master: smartconnect
  irq: auto              # next free lines after the remaps (firmware.wait=poll above 14 blocks)
  disparities: 92
  window: 7
  p1: 8
  p2: 96
  pipeline_depth: 20
  pixel_overhead: 5
vga:
  base: 0
  master: smartconnect
  colour: false
  gain: 32
camera:
  mode: raw
  fps: 30
  power_w: 0.6           # same USB camera as the Zedboard setup
  base: 0xE0002000
firmware:
  frames: 3
  buffering: double
  wait: irq
  buffer_base: 0x10000000
