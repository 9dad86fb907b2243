# Disparity frames of this scenario, written by `stereo-vp regress --update`.
# sha256: SHA-256 of the pixel data (rows top to bottom, no padding, as decoded from the PNG).
frames:
  - {file: disparity_0000.png, size: 450x375, type: 8UC1, sha256: afeb0b576fb1ed1d1b53f1c2943e59b0e3b16acc7939d5d0cf3103822d2c4b58}
  - {file: disparity_0001.png, size: 450x375, type: 8UC1, sha256: afeb0b576fb1ed1d1b53f1c2943e59b0e3b16acc7939d5d0cf3103822d2c4b58}
