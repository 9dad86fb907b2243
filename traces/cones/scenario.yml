# Middlebury Cones (450x375), taken as rectified (no remap), D=64 so it fits the width.
platform: platform/zedboard.yml
sets: [image.width=450, image.height=375, sgm.disparities=64]
left: shared:reference/middlebury/Cones/im2.png
right: shared:reference/middlebury/Cones/im6.png
frames: 2
