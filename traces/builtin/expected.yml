# Disparity frames of this scenario, written by `stereo-vp regress --update`.
# sha256: SHA-256 of the pixel data (rows top to bottom, no padding, as decoded from the PNG).
frames:
  - {file: disparity_0000.png, size: 640x480, type: 8UC1, sha256: 77aa37051f14340f88efefdccd924d7ba70c372f0629d03e9f84d01496fb8ab0}
  - {file: disparity_0001.png, size: 640x480, type: 8UC1, sha256: 77aa37051f14340f88efefdccd924d7ba70c372f0629d03e9f84d01496fb8ab0}
  - {file: disparity_0002.png, size: 640x480, type: 8UC1, sha256: 77aa37051f14340f88efefdccd924d7ba70c372f0629d03e9f84d01496fb8ab0}
