"""Tests of the stereo_vp Python module (issue 12 item 4), run by CTest (python/CMakeLists.txt).

The references are independent of the module: the stereo-vp command line on PNG files the test
writes itself (pure-Python PNG writer and reader, no OpenCV), a disparity worked out by hand from
the SPEC text, a numpy transcription of the eval definition, and cv2.remap when python3-opencv
is installed (the command line's `remap` otherwise).
"""

import json
import os
import re
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import zlib

import numpy as np

import stereo_vp

from svp_env import EXE, SHARED_DIR, cv2  # the binary under test, shared/ (reference/), OpenCV if installed


# --- files the command line reads and writes, without the module or OpenCV ---------------------

def png_write(path, img):
    """Grey PNG of 8 or 16 bits, or RGB of 8 bits ((H, W, 3)), no filtering."""
    img = np.ascontiguousarray(img)
    depth = {np.dtype(np.uint8): 8, np.dtype(np.uint16): 16}[img.dtype]
    h, w = img.shape[:2]
    colour = 2 if img.ndim == 3 else 0
    rows = img.astype(">u2").tobytes() if depth == 16 else img.tobytes()
    stride = len(rows) // h
    raw = b"".join(b"\x00" + rows[y * stride:(y + 1) * stride] for y in range(h))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def png_read(path):
    """8-bit grey PNG as the tool writes it (any of the five row filters)."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert (depth, ctype, interlace) == (8, 0, 0), (path, depth, ctype, interlace)
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    out = np.zeros((h, w), np.uint8)
    prev = [0] * w
    for y in range(h):
        f, line = raw[y * (w + 1)], raw[y * (w + 1) + 1:(y + 1) * (w + 1)]
        cur = [0] * w
        for x in range(w):
            a = cur[x - 1] if x else 0
            b = prev[x]
            c = prev[x - 1] if x else 0
            if f == 0:
                p = 0
            elif f == 1:
                p = a
            elif f == 2:
                p = b
            elif f == 3:
                p = (a + b) // 2
            else:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[x] = (line[x] + p) & 255
        out[y] = cur
        prev = cur
    return out


def storage_write(path, map1, map2):
    """An OpenCV FileStorage YAML map (map1 CV_16SC2 + map2 CV_16UC1), written by hand."""
    def matrix(name, m, dt):
        data = ", ".join(str(int(v)) for v in m.ravel())
        return f"{name}: !!opencv-matrix\n   rows: {m.shape[0]}\n   cols: {m.shape[1]}\n   dt: {dt}\n   data: [ {data} ]\n"
    with open(path, "w") as f:
        f.write("%YAML:1.0\n---\n" + matrix("map1", map1, '"2s"') + matrix("map2", map2, "w"))


def cli(*args):
    p = subprocess.run([EXE, *args], stdin=subprocess.DEVNULL, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def cli_ok(testcase, *args):
    code, out, err = cli(*args)
    testcase.assertEqual(code, 0, f"stereo-vp {' '.join(args)}: {err}")
    return out


def stereo_pair(h, w, seed):
    """A textured scene with three depths (8, 20 and 33 px) and sensor noise."""
    rng = np.random.RandomState(seed)
    pad = 40
    tex = rng.randint(0, 256, (h, w + pad)).astype(np.float64)
    k = np.ones(3) / 3  # a little blur, so the census sees structure, not only noise
    tex = np.apply_along_axis(lambda r: np.convolve(r, k, "same"), 1, tex)
    tex = np.apply_along_axis(lambda c: np.convolve(c, k, "same"), 0, tex)
    left = tex[:, pad:]
    disp = np.full((h, w), 8)
    disp[:, w // 2:] = 20
    disp[h // 4:h // 2, w // 4:w // 2] = 33
    xs = np.arange(w)[None, :] + pad - disp  # right(x - d) = left(x)
    right = np.empty_like(left)
    for y in range(h):
        right[y] = np.interp(np.arange(w) + pad, xs[y], left[y])
    noise = rng.normal(0, 2, (2, h, w))
    clip = lambda a: np.clip(np.rint(a), 0, 255).astype(np.uint8)
    return clip(left + noise[0]), clip(right + noise[1])


class Folder(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="test_stereo_vp_")
        self.dir = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def cli_match(self, left, right, sets, threads=None):
        png_write(self.path("l.png"), left)
        png_write(self.path("r.png"), right)
        args = ["match", "--left", self.path("l.png"), "--right", self.path("r.png"), "--out", self.path("d.png")]
        for s in sets:
            args += ["--set", s]
        if threads is not None:
            args += ["--threads", str(threads)]
        cli_ok(self, *args)
        return png_read(self.path("d.png"))


class TestMatch(Folder):
    """stereo_vp.match is bit-exact with `stereo-vp match` on the same images."""

    def check(self, left, right, sets, threads=0, **keys):
        got = stereo_vp.match(left, right, threads=threads, **keys)
        self.assertEqual((got.dtype, got.shape), (np.dtype(np.uint8), left.shape))
        want = self.cli_match(np.ascontiguousarray(left), np.ascontiguousarray(right), sets)
        self.assertGreater(np.count_nonzero(want), want.size // 2, "the scene should give mostly valid disparities")
        diff = np.count_nonzero(got != want)
        self.assertEqual(diff, 0, f"{diff} of {want.size} pixels differ from stereo-vp match ({sets})")
        return got

    def test_spec_defaults(self):
        left, right = stereo_pair(150, 200, seed=1)
        got = self.check(left, right, [])
        # and the scene's depths come out where they are (a sanity check of the pair itself)
        self.assertEqual(np.bincount(got[20:30, 110:190].ravel()).argmax(), 20)

    def test_keys_of_the_issue(self):
        left, right = stereo_pair(120, 160, seed=2)
        self.check(left, right, ["sgm.disparities=64", "sgm.window=5", "sgm.p1=8", "sgm.p2=96", "sgm.blocks=5"],
                   threads=2, disparities=64, window=5, p1=8, p2=96, blocks=5)

    def test_board_options_through_set_dict(self):
        left, right = stereo_pair(90, 130, seed=3)
        keys = {"sgm.disparities": 48, "sgm.window": 9, "sgm.p1": 4, "sgm.p2": 40, "sgm.blocks": 3,
                "sgm.census_compare": "le", "sgm.out_col_shift": 4, "sgm.section_overlap": 10}
        got = self.check(left, right, [f"{k}={v}" for k, v in keys.items()], threads=1, set=keys)
        # the same keys as keyword arguments give the same array
        kw = {k[len("sgm."):]: v for k, v in keys.items()}
        np.testing.assert_array_equal(stereo_vp.match(left, right, **kw), got)

    def test_arithmetic_knobs(self):
        # sgm.cost_bits / sgm.paths (README "Arithmetic knobs"), keywords and set= alike
        left, right = stereo_pair(100, 140, seed=6)
        got = self.check(left, right, ["sgm.cost_bits=5", "sgm.paths=t+l", "sgm.disparities=48"],
                         cost_bits=5, paths="t+l", disparities=48)
        np.testing.assert_array_equal(stereo_vp.match(left, right, set={"sgm.cost_bits": 5, "sgm.paths": "l+t",
                                                                        "sgm.disparities": 48}), got)
        self.assertGreater(np.count_nonzero(got != stereo_vp.match(left, right, disparities=48)), 0)
        with self.assertRaisesRegex(ValueError, r"sgm.cost_bits = 4 is out of range \[5, 8\]"):
            stereo_vp.match(left, right, cost_bits=4)
        with self.assertRaisesRegex(ValueError, "'x' is not a path"):
            stereo_vp.match(left, right, paths="l+x")

    def test_d256_w3_one_section(self):
        left, right = stereo_pair(40, 300, seed=4)
        self.check(left, right, ["sgm.disparities=256", "sgm.window=3", "sgm.blocks=1"],
                   disparities=256, window=3, blocks=1)

    def test_strided_inputs_are_copied_not_changed(self):
        big_l, big_r = stereo_pair(160, 240, seed=5)
        left, right = big_l[::2, ::2], np.asfortranarray(big_r[::2, ::2])
        self.assertFalse(left.flags.c_contiguous or right.flags.c_contiguous)
        before = left.copy(), right.copy()
        self.check(left, right, ["sgm.disparities=32"], disparities=32)
        np.testing.assert_array_equal(left, before[0])
        np.testing.assert_array_equal(right, before[1])

    def test_threads_do_not_change_the_result(self):
        left, right = stereo_pair(100, 140, seed=6)
        one = stereo_vp.match(left, right, disparities=40, threads=1)
        for t in (0, 2, 7):
            np.testing.assert_array_equal(stereo_vp.match(left, right, disparities=40, threads=t), one)

    def test_threads_of_python_side_by_side(self):
        pairs = [stereo_pair(80, 120, seed=60 + i) for i in range(4)]
        alone = [stereo_vp.match(l, r, disparities=36, threads=1) for l, r in pairs]
        got = [None] * 4

        def work(i):
            got[i] = stereo_vp.match(*pairs[i], disparities=36, threads=1)

        threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for a, g in zip(alone, got):
            np.testing.assert_array_equal(g, a)

    def test_gil_released_while_matching(self):
        # With a switch interval of 100 s the interpreter never takes the GIL from a thread: the
        # main thread runs again during the match only if the module releases it. The match
        # (1280x960, D = 256, one thread) lasts tens of ms; the main thread wakes in microseconds.
        rng = np.random.RandomState(7)  # the content does not matter here
        left, right = (rng.randint(0, 256, (960, 1280)).astype(np.uint8) for _ in range(2))
        state = {"done": False}
        started = threading.Event()

        def worker():
            started.set()
            stereo_vp.match(left, right, disparities=256, threads=1)
            state["done"] = True

        old = sys.getswitchinterval()
        sys.setswitchinterval(100.0)
        try:
            t = threading.Thread(target=worker)
            t.start()
            started.wait()
            ran_during_match = not state["done"]
            t.join()
        finally:
            sys.setswitchinterval(old)
        self.assertTrue(state["done"])
        self.assertTrue(ran_during_match, "the main thread could not run while match computed: GIL held")


class TestHandWorked(unittest.TestCase):
    """A 5x3 pair worked out by hand from SPEC 2-5 (w = 3, r = 1, D = 2, one section).

    Left row 1 = 10 20 30 40 30, right row 1 = 10 20 30 25 40; row 0 is 200 and row 2 is 0 in
    both, so at every census-valid pixel (x = 1..3, y = 1) the window's top row gives 0 bits and
    its bottom row 1 bits, and only bit 3 (left neighbour < centre) and bit 4 (right neighbour <
    centre) depend on x: (bit3, bit4) = left x=1 (1,0), x=2 (1,0), x=3 (1,1);
    right x=1 (1,0), x=2 (1,1), x=3 (0,0).
    Costs (popcount of XOR; CMAX = 8 when x - d < r): C(1,.) = (0, 8); C(2,.) = (1, 0);
    C(3,.) = (2, 0). Every pixel of row 0 and (0,1) has only CMAX costs and neighbours outside
    (T = 0) or with L = (8, 8) (T = min(8, 8+P1, 8+P2) - 8 = 0), so its L is (8, 8) and its T is 0.
    L(1,1) = C(1,1) = (0, 8), M = 0, T(0) = 0, T(1) = min(8, 0+P1, 0+P2) = min(8, P1).
    L(2,1) = (1, 0 + (min(8, P1) >> 2)):
      P1 = 8: (1, 2) -> d = 0 (the raw cost alone says 1);  P1 = 4: (1, 1), a tie -> the smaller,
      d = 0;  P1 = 3 or 0: (1, 0) -> d = 1.
    L(3,1) = C(3,1) + (T of (2,1)) >> 2 with that T at most 1 (P1 = 8: T = (0, 1); 4: (0, 0);
      3: (1, 0); 0: (0, 0)), so (2, 0) -> d = 1 for every P1.
    Pixels that are not census-valid are 0 (SPEC 5).
    """

    LEFT = np.array([[200] * 5, [10, 20, 30, 40, 30], [0] * 5], np.uint8)
    RIGHT = np.array([[200] * 5, [10, 20, 30, 25, 40], [0] * 5], np.uint8)

    def expect(self, p1, row1):
        got = stereo_vp.match(self.LEFT, self.RIGHT, disparities=2, window=3, blocks=1, p1=p1, p2=96)
        want = np.zeros((3, 5), np.uint8)
        want[1] = row1
        np.testing.assert_array_equal(got, want, f"P1 = {p1}")

    def test_p1_8_smooths_the_raw_minimum_away(self):
        self.expect(8, [0, 0, 0, 1, 0])

    def test_p1_4_tie_goes_to_the_smaller_disparity(self):
        self.expect(4, [0, 0, 0, 1, 0])

    def test_p1_3_shift_truncates(self):
        self.expect(3, [0, 0, 1, 1, 0])

    def test_p1_0(self):
        self.expect(0, [0, 0, 1, 1, 0])


class TestMgm(unittest.TestCase):
    """stereo_vp.StereoMGM_create(...).compute(): cv2.StereoSGBM's names and output format, and
    bit-exact with stereo_vp.match on the same keys (issue 24 item 7)."""

    def cv_format(self, d, min_disparity=0):
        return np.where(d == 0, (min_disparity - 1) * 16, d.astype(np.int32) * 16).astype(np.int16)

    def test_defaults_are_match_defaults(self):
        left, right = stereo_pair(90, 130, seed=11)
        mgm = stereo_vp.StereoMGM_create()
        got = mgm.compute(left, right)
        self.assertEqual((got.dtype, got.shape), (np.dtype(np.int16), left.shape))
        d = stereo_vp.match(left, right)
        self.assertGreater(np.count_nonzero(d), d.size // 2)
        np.testing.assert_array_equal(got, self.cv_format(d))
        self.assertEqual(np.count_nonzero(got == -16), np.count_nonzero(d == 0))
        self.assertEqual((mgm.getNumDisparities(), mgm.getBlockSize(), mgm.getP1(), mgm.getP2()), (92, 7, 8, 96))

    def test_cv_names_are_the_sgm_keys(self):
        left, right = stereo_pair(80, 120, seed=12)
        mgm = stereo_vp.StereoMGM_create(numDisparities=48, blockSize=5, P1=4, P2=40, blocks=3,
                                         censusCompare="le", outColShift=2, sectionOverlap=6, threads=2,
                                         uniquenessRatio=0, speckleWindowSize=0, speckleRange=0)
        d = stereo_vp.match(left, right, disparities=48, window=5, p1=4, p2=40, blocks=3, census_compare="le",
                            out_col_shift=2, section_overlap=6)
        np.testing.assert_array_equal(mgm.compute(left, right), self.cv_format(d))
        # cv2's optional output array, and the setters
        out = np.zeros(left.shape, np.int16)
        self.assertIs(mgm.compute(left, right, out), out)
        np.testing.assert_array_equal(out, self.cv_format(d))
        mgm.setNumDisparities(32)
        mgm.setBlockSize(3)
        d2 = stereo_vp.match(left, right, disparities=32, window=3, p1=4, p2=40, blocks=3, census_compare="le",
                             out_col_shift=2, section_overlap=6)
        self.assertFalse(np.array_equal(d2, d))
        np.testing.assert_array_equal(mgm.compute(left, right), self.cv_format(d2))

    def test_min_disparity_is_d_first(self):
        left, right = stereo_pair(80, 120, seed=13)
        mgm = stereo_vp.StereoMGM_create(minDisparity=4, numDisparities=40)
        self.assertIn("sgm.d_first=4", mgm.sets)
        self.assertIn("sgm.disparities=44", mgm.sets)
        d = stereo_vp.match(left, right, d_first=4, disparities=44)
        np.testing.assert_array_equal(mgm.compute(left, right), self.cv_format(d, 4))

    def test_refusals(self):
        cases = [
            (dict(disp12MaxDiff=1), "disp12MaxDiff = 1: not supported (the model has no left-right check"),
            (dict(preFilterCap=63), "preFilterCap = 63: not supported"),
            (dict(mode=1), "mode = 1: not supported"),
            (dict(uniquenessRatio=10), "uniquenessRatio = 10: only 0 (off) is supported"),
            (dict(speckleWindowSize=100), "speckleWindowSize = 100: only 0 (off)"),
            (dict(numDisparities=300), "numDisparities = 300 is out of range [1, 256]"),
            (dict(blockSize=4), "sgm.window"),
            (dict(censusCompare="ge"), "sgm.census_compare"),
            (dict(set={"sgm.window": 5}), "set: sgm.window is a named parameter here"),
        ]
        for kw, msg in cases:
            with self.subTest(kw=kw):
                with self.assertRaises(ValueError) as e:
                    stereo_vp.StereoMGM_create(**kw)
                self.assertIn(msg, str(e.exception))
        with self.assertRaises(TypeError):
            stereo_vp.StereoMGM_create(numDisparity=64)  # a misspelt name is not taken silently
        mgm = stereo_vp.StereoMGM_create()
        with self.assertRaises(ValueError):
            mgm.setBlockSize(10)
        self.assertEqual(mgm.getBlockSize(), 7, "a refused setter leaves the matcher as it was")
        with self.assertRaises(ValueError):
            mgm.compute(np.zeros((40, 60), np.uint8), np.zeros((40, 60), np.float32))


class TestStubs(unittest.TestCase):
    """The type stubs (__init__.pyi) name the module's public names, with the same parameters."""

    def test_stub_names_and_parameters(self):
        import ast
        import inspect
        stub = os.path.join(os.path.dirname(stereo_vp.__file__), "__init__.pyi")
        tree = ast.parse(open(stub).read())
        top = {n.name: n for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
        self.assertEqual(sorted(top), sorted(stereo_vp.__all__))

        def params(fn):
            a = fn.args
            names = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]
            return names + (["*" + a.vararg.arg] if a.vararg else []) + (["**" + a.kwarg.arg] if a.kwarg else [])

        def real(obj):
            out = []
            for p in inspect.signature(obj).parameters.values():
                out.append({p.VAR_POSITIONAL: "*", p.VAR_KEYWORD: "**"}.get(p.kind, "") + p.name)
            return out

        for name, node in top.items():
            obj = getattr(stereo_vp, name)
            if isinstance(node, ast.FunctionDef):
                self.assertEqual(params(node), real(obj), name)
                continue
            methods = {n.name: n for n in node.body if isinstance(n, ast.FunctionDef)}
            public = {k for k, v in vars(obj).items() if callable(v) or isinstance(v, property)}
            public = {k for k in public if not k.startswith("_") or k == "__init__"}
            if name == "RunError":
                public |= {"__init__"}
            self.assertEqual(sorted(methods), sorted(public), name)
            for m, fn in methods.items():
                member = vars(obj)[m]
                if isinstance(member, property):
                    continue
                self.assertEqual(params(fn), real(member), f"{name}.{m}")


class TestDocs(unittest.TestCase):
    """match's defaults as its docstring, docs/python.md and any other guide give them are the model's
    (`stereo-vp keys`): the README said 64 / 5 / "le" once (issue 24 item 7)."""

    DEFAULTS = re.compile(r'disparities=(\d+), window=(\d+), p1=(\d+), p2=(\d+), blocks=(\d+), '
                          r'census_compare="(\w+)", out_col_shift=(-?\d+), section_overlap=(\d+)')

    def test_match_defaults(self):
        keys = {}
        for line in cli_ok(self, "keys").splitlines():
            f = line.split()
            if f and f[0].startswith("sgm."):
                keys[f[0][len("sgm."):]] = f[1]
        want = tuple(keys[k] for k in ("disparities", "window", "p1", "p2", "blocks", "census_compare",
                                       "out_col_shift", "section_overlap"))
        top = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")

        def read(*path):
            with open(os.path.join(top, *path)) as f:
                return f.read()

        texts = [("match's docstring", stereo_vp.match.__doc__, True), ("docs/python.md", read("docs", "python.md"), True),
                 ("README.md", read("README.md"), False)]
        # any other guide that lists them must list the model's too (the README is a landing page now)
        for name in sorted(os.listdir(os.path.join(top, "docs"))):
            if name.endswith(".md") and name != "python.md":
                texts.append(("docs/" + name, read("docs", name), False))
        for where, text, required in texts:
            found = self.DEFAULTS.findall(" ".join(text.split()))  # across line breaks
            if required:
                self.assertTrue(found, f"{where} lists no match defaults (disparities=.., window=.., ...)")
            for f in found:
                self.assertEqual(f, want, f"{where}: match's defaults are not the model's (stereo-vp keys)")


class TestEval(Folder):
    """stereo_vp.eval: the numbers of `stereo-vp eval --json`, and of the definition in numpy."""

    def case(self, seed=11, h=60, w=80):
        rng = np.random.RandomState(seed)
        truth = rng.uniform(1, 60, (h, w))
        gt = np.rint(truth * 256).astype(np.uint16)
        gt[rng.uniform(size=(h, w)) < 0.15] = 0  # unknown
        disp = np.clip(np.rint(truth + rng.normal(0, 3, (h, w))), 0, 255).astype(np.uint8)
        disp[rng.uniform(size=(h, w)) < 0.05] = 0  # invalid
        mask = rng.uniform(size=(h, w)) < 0.7
        return disp, gt, mask

    def numpy_eval(self, disp, gt, scale, mask, x_min, thresholds):
        keep = (gt > 0) & mask
        keep[:, :x_min] = False
        e = np.abs(disp[keep].astype(np.float64) - gt[keep] / scale)
        out = {"pixels": int(keep.sum()), "rmse": float(np.sqrt(np.mean(e * e))),
               "invalid": int(np.count_nonzero(disp[keep] == 0))}
        for t in thresholds:
            out[f"bad_{t:g}_pct"] = 100.0 * np.count_nonzero(e > t) / keep.sum()
        return out

    def assert_same(self, got, want, tol):
        self.assertEqual(sorted(got), sorted(want))
        for k in want:
            if isinstance(want[k], int):
                self.assertEqual(got[k], want[k], k)
            else:
                self.assertAlmostEqual(got[k], want[k], delta=tol, msg=k)

    def test_against_the_command_line(self):
        disp, gt, mask = self.case()
        png_write(self.path("d.png"), disp)
        png_write(self.path("gt.png"), gt)
        png_write(self.path("m.png"), mask.astype(np.uint8) * 255)
        thresholds = (1, 5, 0.5, 2.25)
        args = ["eval", "--disparity", self.path("d.png"), "--gt", self.path("gt.png"), "--gt-scale", "256",
                "--mask", self.path("m.png"), "--x-min", "7", "--json"]
        for t in thresholds:
            args += ["--threshold", f"{t:g}"]
        want = json.loads(cli_ok(self, *args))
        got = stereo_vp.eval(disp, gt, 256, mask=mask, x_min=7, thresholds=thresholds)
        self.assert_same(got, want, 5.1e-5)  # the command line prints 4 decimals
        self.assert_same(got, self.numpy_eval(disp, gt, 256, mask, 7, thresholds), 1e-9)

    def test_defaults_and_gt_types(self):
        disp, gt, mask = self.case(seed=12)
        want = self.numpy_eval(disp, gt, 256, np.ones_like(mask), 0, (1, 5))
        self.assert_same(stereo_vp.eval(disp, gt, 256), want, 1e-9)
        self.assert_same(stereo_vp.eval(disp, gt.astype(np.float32), 256.0), want, 1e-9)
        gt8 = (gt // 256).astype(np.uint8)
        self.assert_same(stereo_vp.eval(disp, gt8, 1, mask=mask.astype(np.uint8) * 3),
                         self.numpy_eval(disp, gt8, 1, mask, 0, (1, 5)), 1e-9)

    def test_non_finite_ground_truth_is_unknown(self):
        # NaN and Inf in a float ground truth are unknown pixels, like 0 (Middlebury: Inf in a PFM);
        # counted, they made every figure nan (issue 21)
        disp, gt, mask = self.case(seed=14)
        g = gt.astype(np.float32)
        g[0, :5], g[1, :5] = np.nan, np.inf
        g[2, :5] = -np.inf
        zeroed = g.copy()
        zeroed[~np.isfinite(zeroed)] = 0
        got = stereo_vp.eval(disp, g, 256.0)
        self.assert_same(got, stereo_vp.eval(disp, zeroed, 256.0), 0)
        self.assertTrue(np.isfinite(got["rmse"]), got)
        with self.assertRaisesRegex(ValueError, "no pixel has known ground truth"):
            stereo_vp.eval(disp, np.full_like(g, np.nan), 256.0)

    def test_refusals(self):
        disp, gt, mask = self.case(seed=13)
        with self.assertRaisesRegex(ValueError, "no pixel has known ground truth"):
            stereo_vp.eval(disp, np.zeros_like(gt), 256)
        with self.assertRaisesRegex(ValueError, "disparity is 79x60 but ground truth is 80x60"):
            stereo_vp.eval(disp[:, 1:], gt, 256)
        with self.assertRaisesRegex(ValueError, "disparity: expected dtype uint8, got uint16"):
            stereo_vp.eval(gt, gt, 256)
        with self.assertRaisesRegex(ValueError, "gt: expected dtype uint8, uint16 or float32, got int32"):
            stereo_vp.eval(disp, gt.astype(np.int32), 256)
        with self.assertRaisesRegex(ValueError, "gt-scale 0 must be a positive number"):
            stereo_vp.eval(disp, gt, 0)
        with self.assertRaisesRegex(ValueError, r"gt-scale 1e\+308 is out of range \[1e-06, 1e\+06\]"):
            stereo_vp.eval(disp, gt, 1e308)
        with self.assertRaisesRegex(ValueError, r"x-min 80 is out of range \[0, 79\]"):
            stereo_vp.eval(disp, gt, 256, x_min=80)
        with self.assertRaisesRegex(ValueError, "mask size differs"):
            stereo_vp.eval(disp, gt, 256, mask=mask[1:])
        with self.assertRaisesRegex(ValueError, "threshold -1 must be a number >= 0"):
            stereo_vp.eval(disp, gt, 256, thresholds=(1, -1))
        with self.assertRaisesRegex(ValueError, "thresholds"):
            stereo_vp.eval(disp, gt, 256, thresholds="15")


class TestRemap(Folder):
    """stereo_vp.remap / load_map: bit-exact with cv2.remap (or the command line's remap)."""

    def lens_map(self, h, w):
        """A real lens model's map in OpenCV's fixed-point form (map1 (x, y) int16, map2 index)."""
        fx, cx, cy = 0.9 * w, w / 2 + 3.3, h / 2 - 2.1
        k = np.array([[fx, 0, cx], [0, fx, cy], [0, 0, 1]])
        dist = np.array([-0.28, 0.09, 0.001, -0.0005, 0.0])
        if cv2 is not None:
            rot = cv2.Rodrigues(np.array([0.01, -0.02, 0.005]))[0]
            m1, m2 = cv2.initUndistortRectifyMap(k, dist, rot, k, (w, h), cv2.CV_16SC2)
            return m1, m2
        # Without OpenCV: the same model (no rotation), quantised as convertMaps does (round to 1/32).
        xs, ys = np.meshgrid((np.arange(w) - cx) / fx, (np.arange(h) - cy) / fx)
        r2 = xs * xs + ys * ys
        radial = 1 + dist[0] * r2 + dist[1] * r2 * r2
        u = fx * (xs * radial + 2 * dist[2] * xs * ys + dist[3] * (r2 + 2 * xs * xs)) + cx
        v = fx * (ys * radial + dist[2] * (r2 + 2 * ys * ys) + 2 * dist[3] * xs * ys) + cy
        iu, iv = np.rint(u * 32).astype(np.int32), np.rint(v * 32).astype(np.int32)
        m1 = np.stack([iu >> 5, iv >> 5], axis=-1).astype(np.int16)
        m2 = ((iv & 31) * 32 + (iu & 31)).astype(np.uint16)
        return m1, m2

    def setUp(self):
        super().setUp()
        rng = np.random.RandomState(21)
        self.img = rng.randint(0, 256, (90, 120)).astype(np.uint8)
        self.map1, self.map2 = self.lens_map(90, 120)
        self.assertGreater(np.count_nonzero(self.map2), self.map2.size // 2, "the map should hold fractions")

    @unittest.skipIf(cv2 is None, "python3-opencv not installed (the command-line comparison still runs)")
    def test_against_cv2_remap(self):
        got = stereo_vp.remap(self.img, self.map1, self.map2, arithmetic="opencv")
        want = cv2.remap(self.img, self.map1, self.map2, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT,
                         borderValue=0)
        self.assertEqual(np.count_nonzero(got != want), 0)

    def test_against_the_command_line_and_load_map(self):
        storage_write(self.path("map.yml"), self.map1, self.map2)
        m1, m2 = stereo_vp.load_map(self.path("map.yml"))
        self.assertEqual((m1.dtype, m1.shape, m2.dtype, m2.shape),
                         (np.dtype(np.int16), (90, 120, 2), np.dtype(np.uint16), (90, 120)))
        np.testing.assert_array_equal(m1, self.map1)
        np.testing.assert_array_equal(m2, self.map2)
        png_write(self.path("raw.png"), self.img)
        cli_ok(self, "remap", "--in", self.path("raw.png"), "--map", self.path("map.yml"), "--out", self.path("o.png"))
        want = png_read(self.path("o.png"))
        np.testing.assert_array_equal(stereo_vp.remap(self.img, self.map1, self.map2), want)
        np.testing.assert_array_equal(stereo_vp.remap(self.img, self.path("map.yml")), want)
        cli_ok(self, "remap", "--in", self.path("raw.png"), "--map", self.path("map.yml"), "--out", self.path("c.png"),
               "--set", "remap.arithmetic=opencv")
        np.testing.assert_array_equal(stereo_vp.remap(self.img, self.map1, self.map2, arithmetic="opencv"),
                                      png_read(self.path("c.png")))

    def test_board_arithmetic_is_the_separable_truncating_formula(self):
        """SPEC 7's board formula transcribed in numpy (0 outside the frame)."""
        img, m1, m2 = self.img.astype(np.int64), self.map1.astype(np.int64), self.map2.astype(np.int64)
        h, w = img.shape
        xi, yi, fx, fy = m1[..., 0], m1[..., 1], m2 & 31, m2 >> 5

        def p(x, y):
            inside = (x >= 0) & (x < w) & (y >= 0) & (y < h)
            return np.where(inside, img[np.clip(y, 0, h - 1), np.clip(x, 0, w - 1)], 0)

        a = ((32 - fx) * p(xi, yi) + fx * p(xi + 1, yi)) >> 5
        b = ((32 - fx) * p(xi, yi + 1) + fx * p(xi + 1, yi + 1)) >> 5
        want = ((32 - fy) * a + fy * b) >> 5
        np.testing.assert_array_equal(stereo_vp.remap(self.img, self.map1, self.map2), want.astype(np.uint8))
        np.testing.assert_array_equal(stereo_vp.remap(self.img, self.map1, self.map2, arithmetic="board"),
                                      want.astype(np.uint8))

    def test_board_bin_map_and_capture(self):
        """The board's .bin DDR words and its own remap capture (skipped without ../shared)."""
        ref = os.path.join(SHARED_DIR, "reference")
        binmap = os.path.join(ref, "board", "elp640_left_rmap.bin")
        raw_png = os.path.join(ref, "fpga", "remap", "6c84c44_raw_iml.png")
        if not (os.path.exists(binmap) and os.path.exists(raw_png)):
            self.skipTest("shared reference folder absent: " + ref)
        raw = stereo_vp.read_image(raw_png)
        rec = stereo_vp.read_image(os.path.join(ref, "fpga", "remap", "6c84c44_rec_iml.png"))
        self.assertEqual(np.count_nonzero(stereo_vp.remap(raw, binmap) != rec), 0)
        m1, m2 = stereo_vp.load_map(binmap, size=(640, 480))
        self.assertEqual((m1.shape, m2.shape), ((480, 640, 2), (480, 640)))
        words = np.fromfile(binmap, dtype="<u4").reshape(480, 640)  # [31:21] y, [20:10] x, [9:0] fy*32+fx
        np.testing.assert_array_equal(m1[..., 0], (words >> 10) & 0x7FF)
        np.testing.assert_array_equal(m1[..., 1], words >> 21)
        np.testing.assert_array_equal(m2, words & 0x3FF)
        self.assertGreater(np.count_nonzero(stereo_vp.remap(raw, m1, m2, arithmetic="opencv") != rec), rec.size // 2)
        with self.assertRaisesRegex(ValueError, "needs size=\\(width, height\\)"):
            stereo_vp.load_map(binmap)
        with self.assertRaisesRegex(ValueError, "1228800 bytes"):
            stereo_vp.load_map(binmap, size=(320, 240))
        with self.assertRaisesRegex(ValueError, "arithmetic = 'nearest' is not one of"):
            stereo_vp.remap(raw, m1, m2, arithmetic="nearest")

    def test_refusals(self):
        img, m1, m2 = self.img, self.map1, self.map2
        bad = m2.copy()
        bad[5, 7] = 1024
        with self.assertRaisesRegex(ValueError, r"map2 holds 1024 at \(x=7, y=5\)"):
            stereo_vp.remap(img, m1, bad)
        with self.assertRaisesRegex(ValueError, "map is 120x90 but image is 119x90"):
            stereo_vp.remap(img[:, 1:], m1, m2)
        with self.assertRaisesRegex(ValueError, "map2 is 120x89 but map1 is 120x90"):
            stereo_vp.remap(img, m1, m2[1:])
        with self.assertRaisesRegex(ValueError, "map1: expected dtype int16, got float32"):
            stereo_vp.remap(img, m1.astype(np.float32), m2)
        with self.assertRaisesRegex(ValueError, r"map1: expected shape \(height, width, 2\)"):
            stereo_vp.remap(img, np.zeros((90, 120, 3), np.int16), m2)
        with self.assertRaisesRegex(ValueError, "map1: expected a 3-D array"):
            stereo_vp.remap(img, m2.astype(np.int16), m2)
        with self.assertRaisesRegex(ValueError, "map2 .* is missing"):
            stereo_vp.remap(img, m1)
        with self.assertRaises(FileNotFoundError):
            stereo_vp.load_map(self.path("absent.yml"))
        with open(self.path("junk.yml"), "w") as f:
            f.write("%YAML:1.0\n---\nmap1: 3\n")
        with self.assertRaisesRegex(ValueError, "junk.yml: map1 is not a matrix"):
            stereo_vp.remap(img, self.path("junk.yml"))


class TestFiles(Folder):
    """read_image / write_image read and write as the command line does."""

    def test_colour_inputs_match_the_command_line(self):
        left, right = stereo_pair(60, 90, seed=51)
        rng = np.random.RandomState(52)
        # colour versions of the pair (the tool converts with IMREAD_GRAYSCALE, SPEC 1)
        lc, rc = (np.clip(img[..., None].astype(int) + rng.randint(-40, 40, (60, 90, 3)), 0, 255).astype(np.uint8)
                  for img in (left, right))
        png_write(self.path("lc.png"), lc)
        png_write(self.path("rc.png"), rc)
        cli_ok(self, "match", "--left", self.path("lc.png"), "--right", self.path("rc.png"), "--set", "sgm.disparities=40",
               "--out", self.path("d.png"))
        gl, gr = stereo_vp.read_image(self.path("lc.png")), stereo_vp.read_image(self.path("rc.png"))
        self.assertEqual((gl.dtype, gl.shape), (np.dtype(np.uint8), (60, 90)))
        if cv2 is not None:
            np.testing.assert_array_equal(gl, cv2.imread(self.path("lc.png"), cv2.IMREAD_GRAYSCALE))
        np.testing.assert_array_equal(stereo_vp.match(gl, gr, disparities=40), png_read(self.path("d.png")))

    def test_round_trips(self):
        rng = np.random.RandomState(53)
        img8 = rng.randint(0, 256, (17, 23)).astype(np.uint8)
        img16 = rng.randint(0, 65536, (17, 23)).astype(np.uint16)
        stereo_vp.write_image(self.path("a.png"), img8)
        np.testing.assert_array_equal(png_read(self.path("a.png")), img8)
        stereo_vp.write_image(self.path("a.pgm"), img8)
        np.testing.assert_array_equal(stereo_vp.read_image(self.path("a.pgm")), img8)
        png_write(self.path("b.png"), img16)
        got = stereo_vp.read_image(self.path("b.png"), unchanged=True)
        self.assertEqual(got.dtype, np.dtype(np.uint16))
        np.testing.assert_array_equal(got, img16)
        stereo_vp.write_image(self.path("c.png"), img16)
        np.testing.assert_array_equal(stereo_vp.read_image(self.path("c.png"), unchanged=True), img16)

    def test_refusals(self):
        with self.assertRaises(FileNotFoundError):
            stereo_vp.read_image(self.path("absent.png"))
        with open(self.path("junk.png"), "wb") as f:
            f.write(b"not an image at all")
        with self.assertRaisesRegex(ValueError, "junk.png"):
            stereo_vp.read_image(self.path("junk.png"))
        png_write(self.path("rgb.png"), np.zeros((4, 4, 3), np.uint8))
        with self.assertRaisesRegex(ValueError, "rgb.png: expected a single-channel image"):
            stereo_vp.read_image(self.path("rgb.png"), unchanged=True)
        with self.assertRaisesRegex(ValueError, r"x.jpg: cannot write image \(use .png or .pgm"):
            stereo_vp.write_image(self.path("x.jpg"), np.zeros((4, 4), np.uint8))
        with self.assertRaisesRegex(ValueError, "image: expected dtype uint8 \\(or uint16\\), got float64"):
            stereo_vp.write_image(self.path("x.png"), np.zeros((4, 4)))
        self.assertEqual(sorted(os.listdir(self.dir)), ["junk.png", "rgb.png"], "nothing half-written")


class TestRun(Folder):
    """stereo_vp.run: one `stereo-vp run --json` child per call, the report as a dict."""

    def test_report_and_frames_of_a_rectified_pair(self):
        left, right = stereo_pair(96, 128, seed=31)
        out = self.path("run")
        keys = {"image.width": 128, "image.height": 96, "sgm.disparities": 32, "sgm.blocks": 3, "sgm.p2": 64}
        report = stereo_vp.run(set=keys, frames=2, left=left, right=right, out=out)
        self.assertEqual(report["frames"], 2)
        self.assertTrue(0 < report["fps"] < 1e4, report["fps"])
        self.assertEqual(report["config"]["sgm.disparities"], "32")
        self.assertEqual(report["config"]["camera.mode"], "rectified")
        self.assertEqual(len([b for b in report["blocks"] if "SGM_GreyCost" in b["name"]]), 3)
        with open(os.path.join(out, "report.json")) as f:
            self.assertEqual(json.load(f)["fps"], report["fps"])
        # the platform's disparity frames are the golden model's (SPEC: bit-exact frames)
        want = stereo_vp.match(left, right, disparities=32, blocks=3, p2=64)
        for i in range(2):
            np.testing.assert_array_equal(png_read(os.path.join(out, f"disparity_{i:04d}.png")), want)

    def test_default_board_on_the_builtin_scene(self):
        report = stereo_vp.run(frames=1)
        self.assertEqual(report["frames"], 1)
        self.assertAlmostEqual(report["fps"], 10.19, delta=0.05)  # README: 5 blocks at 100 MHz
        self.assertIn("power_w", report)

    def test_failures(self):
        with self.assertRaises(RuntimeError) as e:
            stereo_vp.run(set={"sgm.bogus": 1}, frames=1)
        self.assertIsInstance(e.exception, stereo_vp.RunError)
        self.assertEqual(e.exception.returncode, 2)
        self.assertRegex(str(e.exception), r"^stereo-vp: error: .*sgm\.bogus")
        self.assertNotIn("\n", str(e.exception))
        with self.assertRaisesRegex(RuntimeError, "frames"):
            stereo_vp.run(frames=0)
        with self.assertRaisesRegex(RuntimeError, "no-such.png"):
            stereo_vp.run(left=self.path("no-such.png"), right=self.path("no-such.png"), frames=1)
        with self.assertRaises(FileNotFoundError):
            stereo_vp.run(exe=self.path("no-stereo-vp"))
        with self.assertRaisesRegex(ValueError, "frames = 1.5 is not a whole number"):
            stereo_vp.run(frames=1.5)
        with self.assertRaisesRegex(ValueError, "left and right go together"):
            stereo_vp.run(left=np.zeros((4, 4), np.uint8))
        with self.assertRaisesRegex(ValueError, "is not a number, a string or a bool"):
            stereo_vp.run(set={"sgm.p1": [8]})
        old = os.environ.get("STEREO_VP_EXE")
        os.environ["STEREO_VP_EXE"] = self.path("nowhere")
        try:
            with self.assertRaisesRegex(FileNotFoundError, "STEREO_VP_EXE"):
                stereo_vp.run(frames=1)
        finally:
            if old is None:
                del os.environ["STEREO_VP_EXE"]
            else:
                os.environ["STEREO_VP_EXE"] = old

    def test_ctrl_c_stops_the_child_cleanly(self):
        # KeyboardInterrupt during a 1000-frame run: the module sends the child exactly one
        # SIGINT (never SIGKILL); the child stops within a simulated millisecond (exit 130) and
        # leaves --out as it was (absent).
        procs, sent = [], []
        real_popen = stereo_vp._subprocess.Popen

        def recording_popen(*a, **kw):
            proc = real_popen(*a, **kw)
            real_send = proc.send_signal
            proc.send_signal = lambda sig: (sent.append(sig), real_send(sig))[1]
            procs.append(proc)
            return proc

        out = self.path("never")
        t0 = time.monotonic()

        def interrupt(signum, frame):
            # once the run is simulating (its first frame is in the hidden staging folder)
            started = any(os.path.exists(os.path.join(self.dir, e, "disparity_0000.png")) for e in os.listdir(self.dir))
            if started or time.monotonic() - t0 > 20:
                signal.setitimer(signal.ITIMER_REAL, 0)
                raise KeyboardInterrupt

        old_handler = signal.signal(signal.SIGALRM, interrupt)
        stereo_vp._subprocess.Popen = recording_popen
        try:
            signal.setitimer(signal.ITIMER_REAL, 0.05, 0.05)
            with self.assertRaises(KeyboardInterrupt):
                stereo_vp.run(frames=1000, out=out)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, old_handler)
            stereo_vp._subprocess.Popen = real_popen
        self.assertLess(time.monotonic() - t0, 40)
        self.assertEqual(len(procs), 1)
        self.assertEqual(sent, [signal.SIGINT])
        code = procs[0].returncode
        # (a crash after the clean stop, ~1 run in 20, was fixed in the tool: it now leaves with _Exit)
        self.assertEqual(code, 130, "stopped by its own SIGINT handling, not killed")
        self.assertFalse(os.path.exists(out))
        self.assertEqual(os.listdir(self.dir), [], "nothing left behind")


class TestErrors(Folder):
    """Bad input: ValueError (TypeError for a non-array) with the command line's one-line message."""

    def test_key_messages_are_the_command_lines(self):
        left, right = stereo_pair(40, 60, seed=41)
        png_write(self.path("l.png"), left)
        png_write(self.path("r.png"), right)
        # one of each kind of refusal (range, odd window, against the image, between keys, choice,
        # not a whole number, unknown key); each is a process start of the tool, ~0.4 s of CPU
        cases = [({"p1": 300}, "sgm.p1=300"), ({"window": 4}, "sgm.window=4"),
                 ({"disparities": 61}, "sgm.disparities=61"), ({"p1": 50, "p2": 40}, "sgm.p1=50 sgm.p2=40"),
                 ({"census_compare": "ge"}, "sgm.census_compare=ge"), ({"p1": 8.0}, "sgm.p1=8.0"),
                 ({"bogus": 1}, "sgm.bogus=1")]
        for keys, sets in cases:
            args = ["match", "--left", self.path("l.png"), "--right", self.path("r.png"), "--out", self.path("d.png")]
            for s in sets.split():
                args += ["--set", s]
            code, _, err = cli(*args)
            self.assertEqual(code, 2, sets)
            prefix = "stereo-vp: error: "
            self.assertTrue(err.startswith(prefix) and err.count("\n") == 1, err)
            with self.assertRaises(ValueError) as e:
                stereo_vp.match(left, right, **keys)
            self.assertEqual(str(e.exception), err[len(prefix):].strip(), sets)
        self.assertFalse(os.path.exists(self.path("d.png")))

    def test_arrays(self):
        img = np.zeros((20, 30), np.uint8)
        checks = [
            ((np.zeros((20, 30, 3), np.uint8), img), ValueError, r"left: expected a 2-D array, got shape \(20, 30, 3\)"),
            ((img, np.zeros(30, np.uint8)), ValueError, r"right: expected a 2-D array, got shape \(30,\)"),
            ((img.astype(np.float32), img), ValueError, "left: expected dtype uint8, got float32"),
            ((img, img.astype(bool)), ValueError, "right: expected dtype uint8, got bool"),
            ((img, img.astype(np.int8)), ValueError, "right: expected dtype uint8, got int8"),
            ((img, img[:, :29]), ValueError, r"left is 30x20 but right is 29x20 \(width x height\)"),
            ((img, img[:19]), ValueError, "left is 30x20 but right is 30x19"),
            ((img.tolist(), img), TypeError, "left: expected a numpy array, got list"),
            ((np.zeros((0, 30), np.uint8),) * 2, ValueError, r"image height = 0 is out of range \[1, 8192\]"),
        ]
        for args, exc, msg in checks:
            with self.assertRaisesRegex(exc, msg):
                stereo_vp.match(*args, disparities=16)

    def test_arguments(self):
        img = np.zeros((20, 30), np.uint8)
        with self.assertRaisesRegex(ValueError, r"threads = 257 is out of range \[0, 256\]"):
            stereo_vp.match(img, img, disparities=16, threads=257)
        with self.assertRaisesRegex(ValueError, r"threads = -1 is out of range"):
            stereo_vp.match(img, img, disparities=16, threads=-1)
        with self.assertRaisesRegex(ValueError, "threads = 1.5 is not a whole number"):
            stereo_vp.match(img, img, disparities=16, threads=1.5)
        with self.assertRaisesRegex(ValueError, r"sgm.p1 is given twice \(as p1= and in set=\)"):
            stereo_vp.match(img, img, disparities=16, p1=8, set={"sgm.p1": 8})
        with self.assertRaisesRegex(ValueError, "set: 'sgm.p1=8' is not a key"):
            stereo_vp.match(img, img, set={"sgm.p1=8": 8})
        with self.assertRaisesRegex(TypeError, "set: expected a dict"):
            stereo_vp.match(img, img, set=["sgm.p1=8"])
        with self.assertRaisesRegex(ValueError, "sgm.p1: 'true' is not a whole number"):
            stereo_vp.match(img, img, disparities=16, p1=True)


if __name__ == "__main__":
    unittest.main()
