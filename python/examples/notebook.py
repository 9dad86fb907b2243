# %% [markdown]
# # stereo-vp from Python
#
# A notebook-style script (cells marked `# %%`, as VS Code / Jupytext read them): simulate the
# Zedboard design, redo its remap and SGM steps on numpy arrays, score them, and try a few
# what-ifs. From the repository, after `make build`:
#
#     PYTHONPATH=build/python python3 python/examples/notebook.py [OUT_DIR]
#
# (Debian's python3, the one python3-numpy is for.) Writes into OUT_DIR (default out/python).

# %%
import os
import sys

import numpy as np

import stereo_vp

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join("out", "python")
run_dir = os.path.join(out, "run")

# %% [markdown]
# ## 1. The default board on the built-in scene
# One `stereo-vp run --json` child process; the report comes back as a dict.

# %%
report = stereo_vp.run(frames=3, out=run_dir)
print(f"{report['fps']:.2f} fps, latency {report['latency_ms']['mean']:.1f} ms, "
      f"{report['power_w']['total']:.2f} W, BRAM36 {report['resources']['bram36']} "
      f"({report['resources']['bram_pct']:.1f} % of the device)")

# %% [markdown]
# ## 2. The remap IPs' work, in Python
# The run wrote the raw camera frames and the maps its remaps decoded.

# %%
rect = {}
for side in ("left", "right"):
    raw = stereo_vp.read_image(os.path.join(run_dir, f"camera_{side}_0000.png"))
    rect[side] = stereo_vp.remap(raw, os.path.join(run_dir, f"remap_{side}_map.yml"))
map1, map2 = stereo_vp.load_map(os.path.join(run_dir, "remap_left_map.yml"))
print("raw", raw.shape, "-> rectified", rect["left"].shape, "| map1", map1.dtype, map1.shape, "map2", map2.dtype)

# %% [markdown]
# ## 3. The golden SGM on the rectified pair is the platform's disparity frame, bit for bit

# %%
disp = stereo_vp.match(rect["left"], rect["right"])  # SPEC defaults: D=92, 7x7, P1=8, P2=96, 5 blocks
frame = stereo_vp.read_image(os.path.join(run_dir, "disparity_0000.png"))
print("equal to the platform's frame 0:", np.array_equal(disp, frame),
      f"({np.count_nonzero(disp != frame)} pixels differ)")
assert np.array_equal(disp, frame), "the golden model and the platform disagree"

# %% [markdown]
# ## 4. Accuracy against the scene's exact ground truth (disparity x 256)

# %%
gt = stereo_vp.read_image(os.path.join(run_dir, "builtin_gt_x256.png"), unchanged=True)
score = stereo_vp.eval(disp, gt, gt_scale=256, x_min=100)
print(f"RMSE {score['rmse']:.2f} px, {score['bad_1_pct']:.1f} % off by > 1 px, "
      f"{score['bad_5_pct']:.1f} % by > 5 px, {score['invalid']} invalid of {score['pixels']}")

# %% [markdown]
# ## 5. What-if on the algorithm: P2 and the census window (golden model only, no SystemC)

# %%
print("window  P2   RMSE  bad>1 %  bad>5 %")
for window in (5, 7, 9):
    for p2 in (32, 96, 200):
        s = stereo_vp.eval(stereo_vp.match(rect["left"], rect["right"], window=window, p2=p2), gt, 256, x_min=100)
        print(f"{window:6d} {p2:4d} {s['rmse']:6.2f} {s['bad_1_pct']:8.1f} {s['bad_5_pct']:8.1f}")

# %% [markdown]
# ## 6. What-if on the hardware: frame rate against the number of SGM blocks
# (each point one child process; `stereo-vp sweep` does the same in parallel, with plots)

# %%
for blocks in (1, 5):
    r = stereo_vp.run(set={"sgm.blocks": blocks}, frames=2)
    print(f"{blocks} blocks: {r['fps']:5.2f} fps, PL {r['power_w']['pl']:.2f} W, BRAM36 {r['resources']['bram36']}")
