# Disparity frames of this scenario, written by `stereo-vp regress --update`.
# sha256: SHA-256 of the pixel data (rows top to bottom, no padding, as decoded from the PNG).
frames:
  - {file: disparity_0000.png, size: 640x480, type: 8UC1, sha256: a7423ffe8503a1a5b5884a9a5b412cb178a0d7966993ff60eabacfadc4b38386}
  - {file: disparity_0001.png, size: 640x480, type: 8UC1, sha256: a7423ffe8503a1a5b5884a9a5b412cb178a0d7966993ff60eabacfadc4b38386}
