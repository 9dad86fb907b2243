# Disparity frames of this scenario, written by `stereo-vp regress --update`.
# sha256: SHA-256 of the pixel data (rows top to bottom, no padding, as decoded from the PNG).
frames:
  - {file: disparity_0000.png, size: 640x480, type: 8UC1, sha256: f00156125574f930c0d7a3a3754ae188ea5d8fd8c4c573d55192540c32a2f8a4}
  - {file: disparity_0001.png, size: 640x480, type: 8UC1, sha256: f00156125574f930c0d7a3a3754ae188ea5d8fd8c4c573d55192540c32a2f8a4}
  - {file: disparity_0002.png, size: 640x480, type: 8UC1, sha256: f00156125574f930c0d7a3a3754ae188ea5d8fd8c4c573d55192540c32a2f8a4}
