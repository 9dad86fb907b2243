# Built-in scene, D=64 and a 5x5 census window.
platform: platform/zedboard.yml
sets: [sgm.disparities=64, sgm.window=5]
frames: 2
