# Built-in scene at 320x240 with the disparity median filter (3x3) after the
# SGM blocks (models/median): the frames are the filter's output.
platform: platform/zedboard.yml
sets: [image.width=320, image.height=240, median.count=1, median.window=3]
frames: 2
