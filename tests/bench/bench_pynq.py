"""Wall time of what a PYNQ user waits for (issue 20: one register access round trip <= 5 us; a one-image
five-block script <= 5 s): the Python client's register read and register_map field read in a loop, and
`python3 -m stereo_vp.pynq python/examples/pynq/five_blocks.py` as called (remaps + five SGM blocks + the
result read back and written), median of 3. Run by `make bench`; skips without ../shared.

    PYTHONPATH=build/python python3 tests/bench/bench_pynq.py [STEREO_VP]
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
shared = os.environ.get("SVP_SHARED_DIR", os.path.join(root, "..", "shared"))
exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "stereo-vp")
if not os.path.exists(os.path.join(shared, "reference", "board", "pynq-z1-5sections.hwh")):
    print("bench_pynq: skipped (no %s/reference)" % shared)
    sys.exit(0)
with tempfile.TemporaryDirectory() as tmp:
    board = os.path.join(tmp, "board")
    subprocess.run(["bash", os.path.join(root, "python", "examples", "pynq", "make_board_root.sh"), shared, board],
                   check=True, stdout=subprocess.DEVNULL)
    env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(exe), "python"))
    loop = os.path.join(tmp, "loop.py")
    with open(loop, "w") as f:
        f.write("import os, sys\nfrom pynq import Overlay\n"
                "ov = Overlay('/home/xilinx/sgm_pynq_ver/census_mgm_multi_bit/design_1.bit')\n"
                "import stereo_vp.pynq as p\nport = p.session().port\nsgm = ov.SGM_GreyCost_0\nrm = sgm.register_map\n"
                "sgm.write(0x10, 0x18000000); sgm.write(0x18, 0x18000000); sgm.write(0x20, 0x18100000)\n"
                "sgm.write(0x00, 0x81)  # runs for ever (auto-restart) while the loop polls, as in a poll loop\n"
                "N = 50000\nfor what, f in (('port read32', lambda: port.read32(0x43C20010)), ('DefaultIP.read', "
                "lambda: sgm.read(0x10)), ('register_map.CTRL.AP_DONE', lambda: rm.CTRL.AP_DONE)):\n"
                "    best = None\n    for rep in range(3):\n        t0 = os.times().elapsed\n"
                "        for i in range(N):\n            f()\n"
                "        t = (os.times().elapsed - t0) / N\n        best = t if best is None else min(best, t)\n"
                "    print('bench_pynq: %-28s %6.2f us wall a round trip (best of 3 x %d)' % (what, best * 1e6, N))\n")
    subprocess.run([sys.executable, "-m", "stereo_vp.pynq", "--exe", exe, "--board-root", board, "--out",
                    os.path.join(tmp, "o0"), loop], check=True, env=env)
    walls = []
    for i in range(3):
        t0 = time.monotonic()
        subprocess.run([sys.executable, "-m", "stereo_vp.pynq", "--exe", exe, "--board-root", board, "--out",
                        os.path.join(tmp, "o%d" % (i + 1)), "--profile", "board",
                        os.path.join(root, "python", "examples", "pynq", "five_blocks.py")],
                       check=True, env=env, stdout=subprocess.DEVNULL)
        walls.append(time.monotonic() - t0)
    print("bench_pynq: five_blocks.py (remaps + 5 SGM blocks, one 640x480 image): %.2f s wall (median of 3: %s)" % (
        statistics.median(walls), ", ".join("%.2f" % w for w in walls)))
