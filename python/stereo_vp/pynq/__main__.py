"""python3 -m stereo_vp.pynq [OPTIONS] SCRIPT.py [ARGS...]: an unmodified PYNQ script on the platform.

The script's `import pynq` is stereo_vp.pynq; its Overlay elaborates the SoC from the .hwh beside
the .bit. What it reads under /home/xilinx/ comes from --board-root (or from what it wrote before);
what it writes there lands in --out under the same relative path (nothing is ever written into the
board root). cv2.VideoCapture(N) gives --camera N's frames at the camera's rate in simulated time;
time.time/perf_counter/monotonic/sleep and cv2.waitKey see simulated time; GUI calls do nothing.
An exception in the script prints its traceback and exits 1, as python does.
"""

import argparse
import builtins
import io
import os
import runpy
import sys
import time
import traceback
import warnings

BOARD_HOME = "/home/xilinx"
# time.time() of simulated time 0 (2020-01-01T00:00:00Z): a fixed epoch, so runs are identical
EPOCH_S = 1577836800.0


def _parse(argv):
    p = argparse.ArgumentParser(prog="python3 -m stereo_vp.pynq",
                                description="run an unmodified PYNQ script against the stereo-vp platform")
    p.add_argument("--board-root", help="what the script's /home/xilinx/ is for reading (default: the script's folder)")
    p.add_argument("--out", default="pynq-out", help="its writes under /home/xilinx/ land here (default pynq-out)")
    p.add_argument("--camera", action="append", default=[], metavar="N=FILE|PATTERN|VIDEO",
                   help="what cv2.VideoCapture(N) returns: an image, a printf pattern of images, or a video")
    p.add_argument("--missing-ip", choices=["error", "stub"], default="error",
                   help="an IP name the .hwh lacks: PYNQ's AttributeError (default) or an unmapped stub")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a platform key, as `run --set`")
    p.add_argument("--profile", help="a named key set, as `run --profile` (board)")
    p.add_argument("--report", help="write the run's report (fps, busy, DDR, resources, hazards) here; "
                                    "the register trace beside it (REPORT_register_trace.txt)")
    p.add_argument("--vcd", help="write a VCD waveform")
    p.add_argument("--timeline", help="write a Chrome/Perfetto trace-event JSON")
    p.add_argument("--max-sim-s", type=float, default=0,
                   help="simulated seconds the script may run (default 3600); past it, one line says what it waited for")
    p.add_argument("--exe", help="the stereo-vp executable (default: as stereo_vp.executable())")
    p.add_argument("script")
    p.add_argument("args", nargs=argparse.REMAINDER)
    return p.parse_args(argv)


class _Paths:
    """/home/xilinx/... -> the board root for reading, --out for writing (and reading back)."""

    def __init__(self, board_root, out):
        self.board = os.path.abspath(board_root)
        self.out = os.path.abspath(out)

    def _rel(self, path):
        if isinstance(path, int):
            return None
        p = os.fsdecode(os.fspath(path))
        if p == BOARD_HOME:
            return ""
        if p.startswith(BOARD_HOME + "/"):
            return p[len(BOARD_HOME) + 1:]
        return None

    def read(self, path):
        rel = self._rel(path)
        if rel is None:
            return path
        written = os.path.join(self.out, rel)
        return written if os.path.exists(written) else os.path.join(self.board, rel)

    def write(self, path):
        rel = self._rel(path)
        if rel is None:
            if not isinstance(path, int):
                target = os.path.abspath(os.fsdecode(os.fspath(path)))
                if target == self.board or target.startswith(self.board + os.sep):
                    raise PermissionError("stereo_vp.pynq: {} is in the board root, which is read-only (write under "
                                          "/home/xilinx/ and it lands in --out)".format(path))
            return path
        target = os.path.join(self.out, rel)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        return target


class _Camera:
    """cv2.VideoCapture(N): frames of --camera N, frame k available at open + k/fps of simulated time."""

    def __init__(self, index, source, fps, clock, sleep, real_capture, imread):
        self.index, self.source, self.fps = index, source, fps
        self._clock, self._sleep, self._imread = clock, sleep, imread
        self._k = 0
        self._opened_at = clock()
        self._video = None
        self._still = None
        if source is None:
            warnings.warn("stereo_vp.pynq: cv2.VideoCapture({}) has no --camera {}=...: it is not opened".format(
                index, index), stacklevel=3)
        elif "%" in source:
            pass
        elif os.path.splitext(source)[1].lower() in (".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".pgm", ".tif", ".tiff"):
            self._still = imread(source, 1)
            if self._still is None:
                raise ValueError("--camera {}={}: not a readable image".format(index, source))
        else:
            self._video = real_capture(source)
            if not self._video.isOpened():
                raise ValueError("--camera {}={}: not a readable video".format(index, source))

    def isOpened(self):
        return self.source is not None

    def read(self):
        if self.source is None:
            return False, None
        due = self._opened_at + self._k / self.fps
        now = self._clock()
        if now < due:
            self._sleep(due - now)
        if self._still is not None:
            frame = self._still.copy()
        elif self._video is not None:
            ok, frame = self._video.read()
            if not ok:
                return False, None
        else:
            frame = self._imread(self.source % self._k, 1)
            if frame is None:
                return False, None
        self._k += 1
        return True, frame

    def grab(self):
        ok, self._grabbed = self.read()
        return ok

    def retrieve(self, *a):
        return (self._grabbed is not None), getattr(self, "_grabbed", None)

    def release(self):
        if self._video is not None:
            self._video.release()
        self.source = None

    def set(self, prop, value):
        return True

    def get(self, prop):
        return 0.0


def _install(args, pynq_module):
    """Points the script's world at the platform: pynq, paths, time, cv2. Returns (paths, clock)."""
    import numpy as np
    board_root = args.board_root or os.path.dirname(os.path.abspath(args.script))
    if not os.path.isdir(board_root):
        raise SystemExit("python3 -m stereo_vp.pynq: --board-root {}: not a folder".format(board_root))
    paths = _Paths(board_root, args.out)
    os.makedirs(paths.out, exist_ok=True)

    def clock():
        s = pynq_module.session()
        if s is not None and not s.finished:
            return s.now_s()
        return pynq_module._pre_ps[0] * 1e-12

    def sleep(seconds):
        if seconds < 0:
            raise ValueError("sleep length must be non-negative")
        ps = int(round(seconds * 1e12))
        s = pynq_module.session()
        if s is not None and not s.finished:
            s.port.sleep_ps(ps)
        else:
            pynq_module._pre_ps[0] += ps

    time.time = lambda: EPOCH_S + clock()
    time.time_ns = lambda: int(EPOCH_S * 1e9) + int(clock() * 1e9)
    time.perf_counter = clock
    time.perf_counter_ns = lambda: int(clock() * 1e9)
    time.monotonic = clock
    time.monotonic_ns = lambda: int(clock() * 1e9)
    time.sleep = sleep

    # paths under /home/xilinx/
    real_open = builtins.open

    def open_(file, mode="r", *a, **k):
        if isinstance(mode, str) and any(c in mode for c in "wax+"):
            return real_open(paths.write(file), mode, *a, **k)
        return real_open(paths.read(file), mode, *a, **k)

    builtins.open = open_
    io.open = open_
    for name in ("exists", "isfile", "isdir", "getsize"):
        real = getattr(os.path, name)
        setattr(os.path, name, (lambda r: lambda p, *a: r(paths.read(p), *a))(real))
    real_listdir = os.listdir
    os.listdir = lambda p=".": real_listdir(paths.read(p))
    real_makedirs, real_mkdir = os.makedirs, os.mkdir
    os.makedirs = lambda p, *a, **k: real_makedirs(paths.write(p) if paths._rel(p) is not None else p, *a, **k)
    os.mkdir = lambda p, *a, **k: real_mkdir(paths.write(p) if paths._rel(p) is not None else p, *a, **k)
    real_fromfile, real_load, real_save = np.fromfile, np.load, np.save
    np.fromfile = lambda file, *a, **k: real_fromfile(paths.read(file) if not hasattr(file, "read") else file, *a, **k)
    np.load = lambda file, *a, **k: real_load(paths.read(file) if not hasattr(file, "read") else file, *a, **k)
    np.save = lambda file, *a, **k: real_save(paths.write(file) if not hasattr(file, "write") else file, *a, **k)

    pynq_module.configure(path_map=paths.read)

    try:
        import cv2
    except ImportError:
        cv2 = None
    if cv2 is not None:
        real_imread, real_imwrite, real_capture = cv2.imread, cv2.imwrite, cv2.VideoCapture
        cameras = {}
        for c in args.camera:
            n, sep, src = c.partition("=")
            if not sep or not n.strip().isdigit() or not src:
                raise SystemExit("python3 -m stereo_vp.pynq: --camera {}: expected N=FILE|PATTERN|VIDEO".format(c))
            if "%" not in src and not os.path.exists(src):
                raise SystemExit("python3 -m stereo_vp.pynq: --camera {}: {} does not exist".format(c, src))
            cameras[int(n)] = os.path.abspath(src)
        fps = 30.0
        for kv in args.set:
            if kv.startswith("camera.fps="):
                try:
                    fps = float(kv.split("=", 1)[1])
                except ValueError:
                    pass  # the platform refuses it with its own message

        def video_capture(source=0, *a):
            if isinstance(source, int):
                return _Camera(source, cameras.get(source), fps, clock, sleep, real_capture, real_imread)
            return real_capture(paths.read(source), *a)

        def wait_key(delay=0):
            sleep(max(delay, 1) / 1000.0)  # (0 waits for ever on the board: one ms here, no key comes)
            return -1

        cv2.imread = lambda f, *a: real_imread(paths.read(f), *a)
        cv2.imwrite = lambda f, img, *a: real_imwrite(paths.write(f), img, *a)
        cv2.VideoCapture = video_capture
        cv2.waitKey = wait_key
        for gui in ("imshow", "namedWindow", "destroyAllWindows", "destroyWindow", "moveWindow", "resizeWindow",
                    "setWindowTitle", "setWindowProperty"):
            if hasattr(cv2, gui):
                setattr(cv2, gui, lambda *a, **k: None)
    return paths, clock


def _describe(addr, write, ip_dict):
    for name, d in ip_dict.items():
        if d["phys_addr"] <= addr < d["phys_addr"] + d["addr_range"]:
            off = addr - d["phys_addr"]
            reg = next((r for r, v in d["registers"].items() if v["address_offset"] == off), "0x%x" % off)
            return "%s %s %s (0x%08x)" % ("writing" if write else "reading", name, reg, addr)
    return "%s 0x%08x" % ("writing" if write else "reading", addr)


def main(argv=None):
    args = _parse(sys.argv[1:] if argv is None else argv)
    if not os.path.isfile(args.script):
        print("python3 -m stereo_vp.pynq: {}: no such script".format(args.script), file=sys.stderr)
        return 2
    from stereo_vp import pynq as pynq_module
    pynq_module.configure(exe=args.exe, set=args.set, profile=args.profile, report=args.report, vcd=args.vcd,
                          timeline=args.timeline, max_sim_s=args.max_sim_s, missing_ip=args.missing_ip)
    for name in ("pynq", "pynq.overlay", "pynq.xlnk", "pynq.mmio", "pynq.pl", "pynq.registers", "pynq.buffer"):
        sys.modules[name] = pynq_module
    script = os.path.abspath(args.script)
    _install(args, pynq_module)
    sys.argv = [script] + list(args.args)
    sys.path.insert(0, os.path.dirname(script))
    status = 0
    try:
        runpy.run_path(script, run_name="__main__")
    except SystemExit as e:
        status = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        if e.code is not None and not isinstance(e.code, int):
            print(e.code, file=sys.stderr)
    except pynq_module.Stalled as e:
        s = pynq_module.session()
        what = str(e)
        if s is not None and what.startswith("reading "):
            what = _describe(int(what.split()[1], 16), False, pynq_module.parse_hwh(s.hwh_path)) + \
                what[len("reading 0x00000000"):] + " (and the other registers it polls do not change either)"
        print("python3 -m stereo_vp.pynq: {} waits for ever: {}".format(args.script, what), file=sys.stderr)
        status = 1
    except pynq_module.TimeLimit as e:
        s = pynq_module.session()
        what = str(e)
        if s is not None:
            ips = pynq_module.parse_hwh(s.hwh_path)
            if what.startswith("reading ") or what.startswith("writing "):
                what = _describe(int(what.split()[1], 16), what.startswith("writing"), ips)
            elif s.port.last_access is not None:
                what += "; its last register access: " + _describe(s.port.last_access[1], s.port.last_access[0], ips)
        print("python3 -m stereo_vp.pynq: {} ran past --max-sim-s {:g} s of simulated time while {}".format(
            args.script, args.max_sim_s or 3600, what), file=sys.stderr)
        status = 1
    except pynq_module.PlatformError as e:
        print("python3 -m stereo_vp.pynq: the platform stopped: {}".format(e), file=sys.stderr)
        status = 1
    except BaseException:
        traceback.print_exc()
        status = 1
    s = pynq_module.session()
    if s is not None and not s.finished:
        try:
            s.finish(status)
        except pynq_module.PlatformError as e:
            print("python3 -m stereo_vp.pynq: the platform stopped: {}".format(e), file=sys.stderr)
            status = status or 1
    sys.stdout.flush()
    return status


if __name__ == "__main__":
    sys.exit(main())
