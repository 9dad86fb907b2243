"""stereo-vp from Python: the golden models on numpy arrays, and whole platform runs.

    import stereo_vp
    disp = stereo_vp.match(left, right, disparities=64, window=5)   # uint8 (H, W), bit-exact with `stereo-vp match`
    mgm = stereo_vp.StereoMGM_create(numDisparities=64, blockSize=5)  # OpenCV's style (cv2.StereoSGBM_create)
    d16 = mgm.compute(left, right)                                  # int16 disparity x 16, as cv2's compute
    rect = stereo_vp.remap(raw, map1, map2)                         # the board's arithmetic; or remap(raw, "map.yml"|"map.bin")
    map1, map2 = stereo_vp.load_map("map.yml")                      # or load_map("rmap.bin", size=(640, 480))
    scores = stereo_vp.eval(disp, gt, gt_scale=256)                 # the dict of `stereo-vp eval --json`
    report = stereo_vp.run(set={"sgm.blocks": 3}, frames=2)         # the dict of `stereo-vp run --json`
    img = stereo_vp.read_image("left.png")                          # as the tool reads --left (8-bit grey)

Images are 2-D numpy arrays of dtype uint8 (height, width). A wrong dtype, shape or size, an
unknown key or an out-of-range value raises ValueError with the command line's one-line message;
nothing is converted or replaced (a strided array is copied to a contiguous one, values unchanged).
A non-array raises TypeError.

run() starts one `stereo-vp run --json` child process per call (SystemC elaborates a design once
per process). The executable is the `exe` argument, else $STEREO_VP_EXE, else the build's own
build/stereo-vp (recorded in _build.py), else an installed package's own PREFIX/bin/stereo-vp
(relative to the package's folder: the Debian package's /usr/lib/python3/dist-packages/stereo_vp,
a virtual environment's lib/python3.X/site-packages/stereo_vp), else `stereo-vp` next to the
package's folder's parent, else `stereo-vp` on PATH.
"""

import json as _json
import numbers as _numbers
import os as _os
import shutil as _shutil
import signal as _signal
import subprocess as _subprocess
import tempfile as _tempfile
import warnings as _warnings
from collections.abc import Mapping as _Mapping

import numpy as _np

from . import _core

try:
    from . import _build
    __version__ = _build.VERSION
except ImportError:  # a copy of the package without the build's record
    _build = None
    __version__ = "unknown"

__all__ = ["match", "remap", "load_map", "eval", "run", "read_image", "write_image", "executable", "RunError",
           "StereoMGM", "StereoMGM_create"]

# stereo-vp match --threads: CLI::Range(0, 256)
_MAX_THREADS = 256


class RunError(RuntimeError):
    """A `stereo-vp run` child failed: str() is the tool's one-line message.

    returncode: its exit code (2 = bad usage or input, 1 = failed, 130/143 = stopped by a signal);
    stderr: everything it wrote on stderr.
    """

    def __init__(self, message, returncode=None, stderr=""):
        super().__init__(message)
        self.returncode = returncode
        self.stderr = stderr


def _value_text(key, value):
    """A key's value as the command line's --set text: never rounded or replaced."""
    if isinstance(value, (bool, _np.bool_)):
        return "true" if value else "false"
    if isinstance(value, str):
        return value
    if isinstance(value, _numbers.Integral):
        return str(int(value))
    if isinstance(value, _numbers.Real):
        return repr(float(value))  # shortest text that reads back as the same double
    raise ValueError(f"{key}: value {value!r} is not a number, a string or a bool")


def _set_list(keys, overrides, prefix):
    """kwargs (prefixed, e.g. p1 -> sgm.p1) and a set={KEY: VALUE} dict -> ['KEY=VALUE', ...]."""
    merged = {}
    for name, value in keys.items():
        merged[prefix + name] = (value, f"{name}=")
    if overrides is not None:
        if not isinstance(overrides, _Mapping):
            raise TypeError(f"set: expected a dict of KEY: VALUE, got {type(overrides).__name__}")
        for key, value in overrides.items():
            if not isinstance(key, str) or not key or "=" in key or "\n" in key:
                raise ValueError(f"set: {key!r} is not a key (e.g. 'sgm.p1')")
            if key in merged:
                raise ValueError(f"{key} is given twice (as {merged[key][1]} and in set=)")
            merged[key] = (value, "set=")
    return [f"{key}={_value_text(key, value)}" for key, (value, _) in merged.items()]


def _whole(name, value, lo, hi):
    if isinstance(value, (bool, _np.bool_)) or not isinstance(value, _numbers.Integral):
        raise ValueError(f"{name} = {value!r} is not a whole number")
    value = int(value)
    if not lo <= value <= hi:
        raise ValueError(f"{name} = {value} is out of range [{lo}, {hi}]")
    return value


def match(left, right, *, threads=0, set=None, **keys):
    """Golden disparity of a rectified pair, bit-exact with `stereo-vp match`.

    left, right: 2-D uint8 arrays of one size (left is the reference).
    keys: the sgm.* keys without "sgm." (disparities=92, window=7, p1=8, p2=96, blocks=5,
    census_compare="lt", out_col_shift=0, section_overlap=0), or set={"sgm.p1": 8}.
    threads: section worker threads, 0 = all cores (the result does not depend on it).
    Returns the disparity, uint8 (H, W), 0 = invalid. The GIL is released while it computes.
    """
    sets = _set_list(keys, set, "sgm.")
    return _core.match(left, right, sets, _whole("threads", threads, 0, _MAX_THREADS))


# cv2.StereoSGBM's parameters the MGM model does not have: each is refused (ValueError) unless
# given as the value with which cv2 itself does nothing.
_CV_OFF = {
    "uniquenessRatio": (0, "the model has no uniqueness check"),
    "speckleWindowSize": (0, "the model has no speckle filter"),
    "speckleRange": (0, "the model has no speckle filter"),
}
_CV_NEVER = {
    "disp12MaxDiff": "the model has no left-right check (cv2.StereoSGBM always does one: 0 means 1 there)",
    "preFilterCap": "the model matches census codes, not a prefiltered image (cv2 clips at max(preFilterCap, 15))",
    "mode": "the model aggregates its own causal paths (sgm.paths), not cv2's SGBM/HH/3WAY modes",
}


class StereoMGM:
    """The golden MGM matcher in OpenCV's style: made by StereoMGM_create(...), compute(left, right).

    The parameters keep cv2.StereoSGBM's names where they mean the same thing:
      minDisparity     first disparity searched (sgm.d_first; > 0 runs the board-faithful kernel, as
                       match(d_first=...) does)
      numDisparities   disparities searched: minDisparity .. minDisparity + numDisparities - 1
                       (sgm.disparities = minDisparity + numDisparities)
      blockSize        the census window (sgm.window: odd, 3..9); cv2's is the SAD block
      P1, P2           the smoothness penalties (sgm.p1, sgm.p2) on the census (Hamming) costs, so
                       their scale is not cv2's (which sums costs over the block: 8*blockSize**2 is
                       typical there; here the defaults are 8 and 96)
    and the model's own: blocks, censusCompare ("lt" | "le"), outColShift, sectionOverlap,
    threads (section workers, 0 = all cores), and set={"sgm.KEY": VALUE} for any other sgm.* key.
    The defaults are the model's (those of stereo_vp.match), not cv2's.

    cv2.StereoSGBM's post-filters are not modelled: uniquenessRatio, speckleWindowSize and
    speckleRange are taken only as 0 (off in cv2 too); disp12MaxDiff, preFilterCap and mode are
    refused. A refused or out-of-range parameter raises ValueError when the matcher is made.
    """

    def __init__(self, minDisparity=0, numDisparities=92, blockSize=7, P1=8, P2=96, *, blocks=5,
                 censusCompare="lt", outColShift=0, sectionOverlap=0, threads=0, set=None, **cv_only):
        for name, value in cv_only.items():
            if name in _CV_NEVER:
                raise ValueError(f"{name} = {value!r}: not supported ({_CV_NEVER[name]})")
            if name in _CV_OFF:
                off, why = _CV_OFF[name]
                if isinstance(value, (bool, _np.bool_)) or value != off:
                    raise ValueError(f"{name} = {value!r}: only {off} (off) is supported ({why})")
                continue
            raise TypeError(f"StereoMGM_create() got an unexpected keyword argument '{name}'")
        self._min = _whole("minDisparity", minDisparity, 0, 255)
        self._num = _whole("numDisparities", numDisparities, 1, 256)
        self._block = _whole("blockSize", blockSize, 0, 255)
        self._p1 = _whole("P1", P1, 0, 255)
        self._p2 = _whole("P2", P2, 0, 255)
        self._keys = {"blocks": blocks, "census_compare": censusCompare, "out_col_shift": outColShift,
                      "section_overlap": sectionOverlap}
        self._set = dict(set) if set is not None else None
        if self._set is not None:
            for key in self._set:
                if key in ("sgm.d_first", "sgm.disparities", "sgm.window", "sgm.p1", "sgm.p2"):
                    raise ValueError(f"set: {key} is a named parameter here (minDisparity, numDisparities, "
                                     "blockSize, P1, P2)")
        self._threads = _whole("threads", threads, 0, _MAX_THREADS)
        _core.check_sgm(self.sets)

    @property
    def sets(self):
        """The sgm.* KEY=VALUE list compute() passes to the model (as `stereo-vp match --set`)."""
        named = {"disparities": self._min + self._num, "window": self._block, "p1": self._p1, "p2": self._p2}
        if self._min:
            named["d_first"] = self._min
        return _set_list({**named, **self._keys}, self._set, "sgm.")

    def compute(self, left, right, disparity=None):
        """Disparity of a rectified pair (2-D uint8 arrays of one size, left the reference), as
        cv2.StereoSGBM.compute returns it: int16 (H, W), the disparity times 16, and
        (minDisparity - 1) * 16 where the model has none (its 0 = invalid, stereo_vp.match).
        The model's disparities are whole pixels, so the 4 fraction bits are always 0.
        disparity: an int16 (H, W) array to write into (cv2's optional output), else a new one."""
        d = _core.match(left, right, self.sets, self._threads)
        out = _np.where(d == 0, _np.int16((self._min - 1) * 16), d.astype(_np.int16) * _np.int16(16))
        if disparity is None:
            return out.astype(_np.int16, copy=False)
        if not isinstance(disparity, _np.ndarray) or disparity.dtype != _np.int16 or disparity.shape != out.shape:
            raise ValueError(f"disparity: expected an int16 array of shape {out.shape}")
        disparity[...] = out
        return disparity

    def _changed(self, **kw):
        new = StereoMGM.__new__(StereoMGM)
        new.__dict__.update(self.__dict__)
        new._keys = dict(self._keys)
        for k, v in kw.items():
            setattr(new, k, v)
        _core.check_sgm(new.sets)
        self.__dict__.update(new.__dict__)

    def getMinDisparity(self):
        return self._min

    def setMinDisparity(self, minDisparity):
        self._changed(_min=_whole("minDisparity", minDisparity, 0, 255))

    def getNumDisparities(self):
        return self._num

    def setNumDisparities(self, numDisparities):
        self._changed(_num=_whole("numDisparities", numDisparities, 1, 256))

    def getBlockSize(self):
        return self._block

    def setBlockSize(self, blockSize):
        self._changed(_block=_whole("blockSize", blockSize, 0, 255))

    def getP1(self):
        return self._p1

    def setP1(self, P1):
        self._changed(_p1=_whole("P1", P1, 0, 255))

    def getP2(self):
        return self._p2

    def setP2(self, P2):
        self._changed(_p2=_whole("P2", P2, 0, 255))

    def __repr__(self):
        return f"stereo_vp.StereoMGM({', '.join(self.sets)})"


def StereoMGM_create(minDisparity=0, numDisparities=92, blockSize=7, P1=8, P2=96, **kwargs):
    """A StereoMGM (see its doc), named and called as cv2.StereoSGBM_create is."""
    return StereoMGM(minDisparity, numDisparities, blockSize, P1, P2, **kwargs)


def load_map(path, size=None):
    """A map as (map1 int16 (H, W, 2) of (x, y), map2 uint16 (H, W) of fy*32 + fx), as
    `stereo-vp remap` reads it: an OpenCV FileStorage map (map1/map2 or rmap0/rmap1, fixed or
    float), or the board's DDR words (a path ending in .bin, 4 bytes per pixel, no header:
    size=(width, height) is then required)."""
    path = _os.fspath(path)
    if not _os.path.exists(path):
        raise FileNotFoundError(2, "no such map file", path)
    width, height = 0, 0
    if size is not None:
        if len(size) != 2:
            raise ValueError("load_map: size must be (width, height)")
        width = _whole("size[0] (width)", size[0], 1, 8192)
        height = _whole("size[1] (height)", size[1], 1, 8192)
    if str(path).endswith(".bin") and size is None:
        raise ValueError("load_map: " + str(path) + ": a .bin map (the board's DDR words) needs size=(width, height)")
    return _core.load_map(path, width, height)


def remap(image, map1, map2=None, arithmetic="board"):
    """Fixed-point bilinear remap (SPEC 7), bit-exact with `stereo-vp remap`.

    arithmetic="board" (the default): the board's remap_hls IP, separable, truncated after each
    pass (equals every pixel of the board's captures); "opencv": bit-exact with cv2.remap(image,
    map1, map2, cv2.INTER_LINEAR, borderValue=0) on OpenCV's CV_16SC2 + CV_16UC1 pair.
    map1: int16 (H, W, 2) with map2 uint16 (H, W); or map1 = the path of a map file (map2 None):
    a FileStorage map, or the board's .bin DDR words for a frame of the image's size.
    The image must have the map's size (as `stereo-vp remap` requires). Returns uint8 (H, W).
    """
    if arithmetic not in ("board", "opencv"):
        raise ValueError("remap: arithmetic = %r is not one of 'board', 'opencv'" % (arithmetic,))
    if isinstance(map1, (str, bytes, _os.PathLike)):
        if map2 is not None:
            raise ValueError("remap: map2 must be None when map1 is a map file")
        path, size = _os.fsdecode(map1), None
        if path.endswith(".bin"):  # the board's words: a map for a frame of the image's size
            shape = getattr(image, "shape", None)
            if shape is None or len(shape) != 2:
                raise TypeError("remap: image must be a 2-D uint8 array")
            size = (shape[1], shape[0])
        map1, map2 = load_map(path, size)
    elif map2 is None:
        raise ValueError("remap: map2 (uint16 (H, W) interpolation indices) is missing")
    return _core.remap(image, map1, map2, arithmetic)


def eval(disparity, gt, gt_scale, mask=None, x_min=0, thresholds=(1, 5)):
    """Accuracy against ground truth, the numbers of `stereo-vp eval --json` (unrounded).

    disparity: uint8 (H, W); gt: uint8, uint16 or float32 (H, W), gt / gt_scale = disparity in
    pixels, 0, NaN and Inf = unknown (Middlebury: Inf in a PFM); mask: uint8 or bool (H, W), nonzero = evaluated; columns x < x_min ignored.
    Returns {"pixels", "rmse", "invalid", "bad_<T>_pct" per threshold T (percent of pixels with
    |d - gt| > T)}.
    """
    if isinstance(mask, _np.ndarray) and mask.dtype == _np.bool_:
        mask = mask.view(_np.uint8)  # the same bytes, 0/1
    if isinstance(gt_scale, (bool, _np.bool_)) or not isinstance(gt_scale, _numbers.Real):
        raise ValueError(f"gt_scale = {gt_scale!r} is not a number")
    if isinstance(thresholds, (str, bytes)) or not all(
            isinstance(t, _numbers.Real) and not isinstance(t, (bool, _np.bool_)) for t in thresholds):
        raise ValueError(f"thresholds = {thresholds!r}: expected a sequence of numbers")
    x_min = _whole("x_min", x_min, -2**31, 2**31 - 1)  # its range is the image's: checked by the tool
    return _core.eval(disparity, gt, float(gt_scale), mask, x_min, [float(t) for t in thresholds])


def read_image(path, unchanged=False):
    """An image file as the command line reads it: 8-bit grey (SPEC 1, OpenCV IMREAD_GRAYSCALE,
    as `--left/--right`), or with unchanged=True one channel of 8 or 16 bits as it is (as
    `eval --gt/--mask`). The tool's checks apply (format and size from the header, at most 8192
    a side). Returns a 2-D uint8 (or uint16) array."""
    path = _os.fspath(path)
    if not _os.path.exists(path):
        raise FileNotFoundError(2, "no such image file", path)
    return _core.read_image(path, bool(unchanged))


def write_image(path, image):
    """A 2-D uint8 or uint16 array as a lossless PNG or PGM (by the extension), written through a
    temporary file renamed into place, as the tool writes its frames."""
    _core.write_image(_os.fspath(path), image)


def executable(exe=None):
    """The stereo-vp executable run() uses (see the module's doc); FileNotFoundError when none."""
    def usable(p):
        return p and _os.path.isfile(p) and _os.access(p, _os.X_OK)
    if exe is not None:
        exe = _os.fspath(exe)
        if not usable(exe):
            raise FileNotFoundError(2, "exe: no such executable", exe)
        return exe
    env = _os.environ.get("STEREO_VP_EXE")
    if env:
        if not usable(env):
            raise FileNotFoundError(2, "$STEREO_VP_EXE: no such executable", env)
        return env
    here = _os.path.dirname(_os.path.abspath(__file__))
    bindir = getattr(_build, "BINDIR", None)
    for p in (_build.STEREO_VP if _build else None,
              _os.path.join(here, bindir, "stereo-vp") if bindir else None,
              _os.path.join(here, _os.pardir, _os.pardir, "stereo-vp"),
              _shutil.which("stereo-vp")):
        if usable(p):
            return _os.path.normpath(p)
    raise FileNotFoundError(2, "stereo-vp not found (pass exe=, set $STEREO_VP_EXE, or build it: make build)")


def _error_line(stderr, returncode):
    lines = [ln for ln in stderr.splitlines() if ln.strip()]
    errors = [ln for ln in lines if ln.startswith("stereo-vp:") and not ln.startswith("stereo-vp: warning:")]
    if errors:
        return errors[-1]
    if lines:
        return lines[-1]
    return f"stereo-vp run exited with code {returncode} and no message"


def run(platform=None, set=None, frames=None, left=None, right=None, out=None, *, calib=None, video=None,
        vcd=None, timeline=None, exe=None, timeout=None):
    """Simulate the SoC: one `stereo-vp run --json` child process; returns its report as a dict
    (fps, latency_ms, blocks, ports, resources, power_w, frames, ...; README "What a run must report").

    platform: a platform YAML or Vivado .hwh (default platform/zedboard.yml); set: {KEY: VALUE} of any
    platform key (`stereo-vp keys`), values as numbers, strings or bools; frames: disparity frames;
    left/right: rectified input image paths (or printf patterns), or 2-D uint8 arrays (written to a
    temporary folder as PNG); calib: stereo calibration (the inputs are then raw); video: side-by-side
    stereo video; out: output folder (report.json, disparity_NNNN.png, vga.png); vcd/timeline: files;
    exe: the executable (see executable()); timeout: seconds, then the child is stopped (SIGTERM) and
    subprocess.TimeoutExpired raised.

    A failed run raises RunError (a RuntimeError) with the tool's one-line message; its warnings
    ("stereo-vp: warning: ...") become Python RuntimeWarnings. Ctrl-C (KeyboardInterrupt) stops the
    child with one SIGINT, so it removes its temporary files and leaves `out` as it was.
    """
    argv = [executable(exe), "run", "--json"]
    for flag, value in (("--platform", platform), ("--calib", calib), ("--video", video), ("--out", out),
                        ("--vcd", vcd), ("--timeline", timeline)):
        if value is not None:
            argv += [flag, _os.fspath(value)]
    for kv in _set_list({}, set, ""):
        argv += ["--set", kv]
    if frames is not None:
        if isinstance(frames, (bool, _np.bool_)) or not isinstance(frames, _numbers.Integral):
            raise ValueError(f"frames = {frames!r} is not a whole number")
        argv += ["--frames", str(int(frames))]  # its range is checked by the tool
    if (left is None) != (right is None):
        raise ValueError("run: left and right go together")
    with _tempfile.TemporaryDirectory(prefix="stereo_vp_run_") as tmp:
        if left is not None:
            for flag, name, img in (("--left", "left", left), ("--right", "right", right)):
                if isinstance(img, _np.ndarray):
                    path = _os.path.join(tmp, name + ".png")
                    _core.write_image(path, img)
                    img = path
                argv += [flag, _os.fspath(img)]
        stdout, stderr, code = _communicate(argv, timeout)
    for line in stderr.splitlines():
        if line.startswith("stereo-vp: warning:"):
            _warnings.warn(line, RuntimeWarning, stacklevel=2)
    if code != 0:
        raise RunError(_error_line(stderr, code), code, stderr)
    try:
        # Only the JSON document: `run --json --out DIR` still prints "results in DIR" after it
        # (issue 12 item 2 makes stdout the JSON alone); either way the report is the first document.
        report, _ = _json.JSONDecoder().raw_decode(stdout.lstrip())
    except ValueError as e:
        raise RunError(f"stereo-vp run printed no JSON report ({e})", code, stderr) from None
    return report


def _communicate(argv, timeout):
    # Its own session: a terminal's Ctrl-C reaches Python only, which then sends exactly one SIGINT
    # (a second signal would end the tool at once, without its clean-up).
    proc = _subprocess.Popen(argv, stdin=_subprocess.DEVNULL, stdout=_subprocess.PIPE, stderr=_subprocess.PIPE,
                             text=True, start_new_session=True)
    try:
        stdout, stderr = proc.communicate(timeout=timeout)
    except KeyboardInterrupt:
        _stop(proc, _signal.SIGINT)
        raise
    except _subprocess.TimeoutExpired:
        _stop(proc, _signal.SIGTERM)
        raise
    except BaseException:
        proc.kill()
        proc.wait()
        raise
    return stdout, stderr, proc.returncode


def _stop(proc, sig):
    """Ask the child to stop (it does within a simulated millisecond), then wait; kill it if that fails."""
    try:
        proc.send_signal(sig)
        proc.communicate(timeout=30)
    except BaseException:
        proc.kill()
        proc.wait()
