# Disparity frames of this scenario, written by `stereo-vp regress --update`.
# sha256: SHA-256 of the pixel data (rows top to bottom, no padding, as decoded from the PNG).
frames:
  - {file: disparity_0000.png, size: 640x480, type: 8UC1, sha256: 9d7ab34a8da275aef21697075f4e61b4bf5fa359f2d66292caaa683933307e22}
  - {file: disparity_0001.png, size: 640x480, type: 8UC1, sha256: 9d7ab34a8da275aef21697075f4e61b4bf5fa359f2d66292caaa683933307e22}
