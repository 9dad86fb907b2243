# Disparity frames of this scenario, written by `stereo-vp regress --update`.
# sha256: SHA-256 of the pixel data (rows top to bottom, no padding, as decoded from the PNG).
frames:
  - {file: disparity_0000.png, size: 640x480, type: 8UC1, sha256: 2ed25154872da948c22213e9b2fd5de061d50dc0688c87923c257781fd2e4d06}
  - {file: disparity_0001.png, size: 640x480, type: 8UC1, sha256: 2ed25154872da948c22213e9b2fd5de061d50dc0688c87923c257781fd2e4d06}
