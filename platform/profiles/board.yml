# The board-faithful profile: `stereo-vp match|run --profile board`.
# Every option found by comparing the model with the disparity maps read back
# from the authors' board (reference/fpga/outputs); docs/fidelity.md has the
# evidence and README "The board profile" the exact definitions. Keys given
# with --set win over these.
sgm:
  census_compare: le     # bit = I(q) <= I(p)
  edges: stream          # column c holds centre c - r; zeros outside; popcount for every d
  shift_scope: total     # L = min((C + S) >> 2, 255): `cost + sum >> 2` in C
  d_first: 1             # disparities 1 .. D-3 searched: 0 never output, maximum 89 for D = 92
  d_skip_top: 2
  sections: driver       # mgm_overlay_test_image.py: 94-row sections from FILTER_SIZE = 9
  filter_size: 9
  drop_last_rows: true   # rows y >= H - 2r stay 0
  argmin_visible: true   # the output argmin over d <= x only (right centre inside the image); +0.06..+0.24 on every D=92 dump
  top_pad: wrap          # the d+1 term at d = D-3 reads the 255 pad: (255 + P1) mod 256 = P1-1, T mod 256; +0.06..+8.2 on all 17 dumps tried
  near_lag: true         # d = 1 .. r+1 take the cost of d-1 (right window one column right); +0.10..+1.2 on all 17 dumps tried
  sum_bits: 8            # S(d) from an 8-bit adder (wraps): +0.33..+1.55 on all 14 D=92 dumps tried, each at its refitted P2 (0 at P1=1)
  p1: 4                  # calibrated on disp_im_buffer_teddy_7sr_7ws (the D = 92, 7x7 build; P1 scan 1..6)
  p2: 63                 # the same dump's fit with the 8-bit S (P2 32..72: 86.46 .. 87.36 at 63; 64 and up wrap ordinary sums)
