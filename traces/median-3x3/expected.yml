# Disparity frames of this scenario, written by `stereo-vp regress --update`.
# sha256: SHA-256 of the pixel data (rows top to bottom, no padding, as decoded from the PNG).
frames:
  - {file: disparity_0000.png, size: 320x240, type: 8UC1, sha256: 7578563ea599e9ab2832f8fbf068c8ea64f90dc1a2e4d40ad30df9f3160437b2}
  - {file: disparity_0001.png, size: 320x240, type: 8UC1, sha256: 7578563ea599e9ab2832f8fbf068c8ea64f90dc1a2e4d40ad30df9f3160437b2}
