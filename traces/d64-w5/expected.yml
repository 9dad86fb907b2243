# Disparity frames of this scenario, written by `stereo-vp regress --update`.
# sha256: SHA-256 of the pixel data (rows top to bottom, no padding, as decoded from the PNG).
frames:
  - {file: disparity_0000.png, size: 640x480, type: 8UC1, sha256: d1a908178d800b12e2533055dda071743dec20f926880f1007dc9bd2940fe55c}
  - {file: disparity_0001.png, size: 640x480, type: 8UC1, sha256: d1a908178d800b12e2533055dda071743dec20f926880f1007dc9bd2940fe55c}
