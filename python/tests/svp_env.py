"""What the Python tests share (test_stereo_vp, test_pynq, test_board_inputs): the stereo-vp under
test, the shared/ folder with reference/ (the board's maps, captures and dumps; tests that need it
skip without it) and OpenCV's Python module when it is installed."""

import os

import stereo_vp

try:
    import cv2
except ImportError:  # python3-opencv (scripts/install-deps.sh installs it)
    cv2 = None

EXE = os.environ.get("SVP_TEST_STEREO_VP") or stereo_vp.executable()
SHARED_DIR = os.environ.get("SVP_SHARED_DIR") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                                              "shared")
