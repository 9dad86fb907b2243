"""What the board read for the Middlebury dumps: its resize, checked against its own outputs
(issue 19, docs/fidelity.md 7.10). Run by CTest (python/CMakeLists.txt) in Release only.

The authors' script reads ALL-2views/<scene>/view1.png and view5.png with cv2.imread(file, 0)
and makes them 640x480 with cv2.resize (INTER_LINEAR), on the board's ARM. `stereo-vp
agreement` feeds the model the same views resized by this machine's OpenCV. Which resize the
board's OpenCV ran is not recorded, and the model is sensitive to it (a difference of 1 grey
level on a tenth of the pixels moves the agreement by points), so each candidate is written out
here, deliberately plainly, from its own algorithm, and scored against the board's dump with
the dump's own build keys (agreement --json's board_keys):

- cv2.INTER_LINEAR: OpenCV's fixed-point path (11-bit weights, the vertical pass as its SIMD
  code computes it, ((b0 * (R0 >> 4)) >> 16) + ((b1 * (R1 >> 4)) >> 16) + 2 >> 2; universal
  intrinsics, the same arithmetic on x86 and on NEON): what `agreement` uses;
- the same weights with the scalar vertical pass, (b0 * R0 + b1 * R1 + 2^21) >> 22 (an OpenCV
  built without SIMD);
- cv2.INTER_LINEAR_EXACT (bit-exact rounding);
- Carotene's resizeLinearOpenCV (the HAL of ARM builds: 7-bit weights, rows first), as the
  Tegra HAL would run it for a 1-channel upscale;
- cv2.INTER_CUBIC.

The board's dumps settle it: the fixed-point SIMD formula agrees best on both scenes, by 8 to 18
points over every other candidate, and it is what `agreement` feeds the model (its figure for
the dump is the one this test computes with cv2.INTER_LINEAR).
"""

import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

from svp_env import EXE, SHARED_DIR, cv2
REF = os.path.join(SHARED_DIR, "reference")
# scene -> the board's dump of it (the P1 = 2, P2 = 20 builds: docs/fidelity.md 7.2)
DUMPS = {"Books": "disp_im_buffer_books_7sr.png", "Dolls": "disp_im_buffer_Dolls.png"}


def fixed_point_linear(src, width, height, simd):
    """OpenCV's resize INTER_LINEAR for 8-bit images (modules/imgproc/src/resize.cpp, resizeGeneric_
    with HResizeLinear and VResizeLinear), written per formula: per output coordinate
    f = (float)((d + 0.5) * scale - 0.5), s = floor(f), clamped at the edges with weight 0 past
    them, weights round((1 - f) * 2048) and round(f * 2048); rows S[s] * a0 + S[s + 1] * a1
    (S[s] * 2048 at the right edge); then the vertical blend, as the SIMD code or the scalar one."""
    def table(ssz, dsz):
        scale = 1.0 / (dsz / ssz)
        f = ((np.arange(dsz) + 0.5) * scale - 0.5).astype(np.float32)
        s = np.floor(f).astype(np.int64)
        fr = f - s.astype(np.float32)
        fr = np.where(s < 0, np.float32(0), fr)
        s = np.where(s < 0, 0, s)
        edge = s >= ssz - 1
        fr = np.where(edge, np.float32(0), fr).astype(np.float32)
        s = np.where(edge, ssz - 1, s)
        a0 = np.rint((np.float32(1) - fr) * np.float32(2048)).astype(np.int64)
        a1 = np.rint(fr * np.float32(2048)).astype(np.int64)
        return s, np.minimum(s + 1, ssz - 1), a0, a1, edge

    h, w = src.shape
    xs, xs1, a0, a1, xedge = table(w, width)
    ys, ys1, b0, b1, _ = table(h, height)
    S = src.astype(np.int64)
    rows = np.where(xedge[None, :], S[:, xs] * 2048, S[:, xs] * a0 + S[:, xs1] * a1)
    r0, r1, b0, b1 = rows[ys], rows[ys1], b0[:, None], b1[:, None]
    if simd:
        v = (((r0 >> 4) * b0 >> 16) + ((r1 >> 4) * b1 >> 16) + 2) >> 2
    else:
        v = (r0 * b0 + r1 * b1 + (1 << 21)) >> 22
    return np.clip(v, 0, 255).astype(np.uint8)


def carotene_linear(src, width, height):
    """Carotene's resizeLinearOpenCV for one channel scaled up (3rdparty/carotene/src/resize.cpp,
    resizeLinearOpenCVchan): float32 coordinates v = i * ratio + (0.5 * ratio - 0.5) (ARMv7:
    no fused multiply-add), 7-bit weights trunc((upper index - v) * 128); rows first,
    (top * w + bottom * (128 - w) + 64) >> 7, then columns from those the same way."""
    f32 = np.float32
    h, w = src.shape
    wr, hr = f32(1.0 / (width / w)), f32(1.0 / (height / h))
    off_x, off_y = f32(f32(0.5) * wr - f32(0.5)), f32(f32(0.5) * hr - f32(0.5))
    vx = ((np.arange(width, dtype=f32) * wr).astype(f32) + off_x).astype(f32)
    vxi = np.trunc(vx).astype(np.int64)
    hi = vxi + (vxi.astype(f32) < vx)
    wt = np.trunc((hi.astype(f32) - vx) * f32(128)).astype(np.int64) & 0xFF
    lo, hi = np.clip(hi - 1, 0, w - 1), np.clip(hi, 0, w - 1)
    S = src.astype(np.int64)
    out = np.zeros((height, width), np.uint8)
    for r in range(height):
        vy = f32(f32(f32(r) * hr) + off_y)
        top = int(np.floor(vy))
        rw = int(np.trunc(f32(f32(top + 1) - vy) * f32(128))) & 0xFF
        row = ((S[max(top, 0)] * rw + S[min(top + 1, h - 1)] * ((128 - rw) & 0xFF) + 64) >> 7) & 0xFF
        out[r] = ((row[lo] * wt + row[hi] * ((128 - wt) & 0xFF) + 64) >> 7).astype(np.uint8)
    return out


CANDIDATES = {
    "cv2.INTER_LINEAR": lambda a: cv2.resize(a, (640, 480), interpolation=cv2.INTER_LINEAR),
    "fixed point, SIMD vertical pass": lambda a: fixed_point_linear(a, 640, 480, simd=True),
    "fixed point, scalar vertical pass": lambda a: fixed_point_linear(a, 640, 480, simd=False),
    "cv2.INTER_LINEAR_EXACT": lambda a: cv2.resize(a, (640, 480), interpolation=cv2.INTER_LINEAR_EXACT),
    "Carotene resizeLinearOpenCV": lambda a: carotene_linear(a, 640, 480),
    "cv2.INTER_CUBIC": lambda a: cv2.resize(a, (640, 480), interpolation=cv2.INTER_CUBIC),
}


@unittest.skipIf(cv2 is None, "python3-opencv not installed")
class TestBoardInputs(unittest.TestCase):
    def setUp(self):
        for scene, dump in DUMPS.items():
            for f in (os.path.join(REF, "middlebury", scene, "view1.png"), os.path.join(REF, "fpga", "outputs", dump)):
                if not os.path.exists(f):
                    self.skipTest("no reference data (%s): set SVP_SHARED_DIR to the shared/ folder" % f)

    def agreement(self, dump):
        out = subprocess.run([EXE, "agreement", "--shared", SHARED_DIR, "--only", dump, "--json"], capture_output=True,
                             text=True, timeout=120, check=True).stdout
        return json.loads(out)["dumps"][0]

    def test_the_board_resized_with_opencvs_fixed_point_simd_formula(self):
        with tempfile.TemporaryDirectory() as tmp:
            for scene, dump in DUMPS.items():
                ag = self.agreement(dump)
                board = cv2.imread(os.path.join(REF, "fpga", "outputs", dump), cv2.IMREAD_UNCHANGED)
                views = [cv2.imread(os.path.join(REF, "middlebury", scene, v), 0) for v in ("view1.png", "view5.png")]
                eq = {}
                for name, resize in CANDIDATES.items():
                    paths = []
                    for side, view in zip(("left", "right"), views):
                        paths.append(os.path.join(tmp, "%s_%s.png" % (scene, side)))
                        cv2.imwrite(paths[-1], resize(view))
                    out = os.path.join(tmp, scene + "_disp.png")
                    subprocess.run([EXE, "match", "--left", paths[0], "--right", paths[1], "--out", out] +
                                   ag["board_keys"].split(), check=True, capture_output=True, timeout=120)
                    eq[name] = 100.0 * float(np.mean(cv2.imread(out, cv2.IMREAD_UNCHANGED) == board))
                table = ", ".join("%s %.2f" % kv for kv in eq.items())
                # the plain formula is OpenCV's own (a few edge pixels apart), so it scores the same
                self.assertAlmostEqual(eq["fixed point, SIMD vertical pass"], eq["cv2.INTER_LINEAR"], delta=0.5, msg=table)
                for other in ("fixed point, scalar vertical pass", "cv2.INTER_LINEAR_EXACT", "Carotene resizeLinearOpenCV",
                              "cv2.INTER_CUBIC"):
                    self.assertGreater(eq["cv2.INTER_LINEAR"], eq[other] + 5, "%s: %s" % (dump, table))
                # and it is what agreement fed the model
                self.assertAlmostEqual(ag["board"]["all"]["eq_pct"], eq["cv2.INTER_LINEAR"], delta=1e-6, msg=table)
                print("%s: %s" % (dump, table))


if __name__ == "__main__":
    unittest.main()
