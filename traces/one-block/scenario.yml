# Built-in scene on a single SGM block.
platform: platform/zedboard.yml
sets: [sgm.blocks=1]
frames: 2
