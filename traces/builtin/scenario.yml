# The paper's board with the built-in scene: raw camera frames, 2 remaps, 5 SGM blocks, D=92.
platform: platform/zedboard.yml
frames: 3
