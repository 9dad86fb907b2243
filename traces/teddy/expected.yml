# Disparity frames of this scenario, written by `stereo-vp regress --update`.
# sha256: SHA-256 of the pixel data (rows top to bottom, no padding, as decoded from the PNG).
frames:
  - {file: disparity_0000.png, size: 450x375, type: 8UC1, sha256: 1c9b11f4fdba45cf4c6bd140c7124d0365d7bc761e12bdce7987ccc170285a4d}
  - {file: disparity_0001.png, size: 450x375, type: 8UC1, sha256: 1c9b11f4fdba45cf4c6bd140c7124d0365d7bc761e12bdce7987ccc170285a4d}
