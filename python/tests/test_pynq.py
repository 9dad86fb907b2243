"""stereo_vp.pynq: PYNQ scripts in the style of the authors' driver (temburuyk/sgm_pynq_ver), run unmodified
by `python3 -m stereo_vp.pynq` against the platform elaborated from the authors' .hwh, each compared bit for
bit with `stereo-vp match` / `remap` of the same inputs, and their register traces with `run`'s firmware.

The board root is made per test in a temporary folder from ../shared/reference (the .hwh beside an empty
design_1.bit, the ELP .bin maps, the Teddy inputs); without ../shared the tests skip.
"""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest

import numpy as np

import stereo_vp
from svp_env import EXE, SHARED_DIR as SHARED, cv2
REF = os.path.join(SHARED, "reference")
HWH = os.path.join(REF, "board", "pynq-z1-5sections.hwh")
BIT = "/home/xilinx/sgm_pynq_ver/census_mgm_multi_bit/design_1.bit"

# What the authors' scripts share: the buffer layout in one 0x0A00000-byte CMA buffer and the
# driver's section arithmetic (mgm_overlay_test_image.py).
PRELUDE = textwrap.dedent("""\
    from pynq import Overlay
    from pynq import Xlnk
    import numpy as np
    import cv2
    import time

    IMG_WIDTH = 640
    IMG_HEIGHT = 480
    FILTER_SIZE = 9
    FILTER_OFFS = int(FILTER_SIZE / 2)
    SECTIONS = 5
    SECTION_HEIGHT = int((IMG_HEIGHT - 2 * FILTER_OFFS) / SECTIONS)
    ADDRESS_OFFSET = SECTION_HEIGHT * IMG_WIDTH
    image_size = IMG_WIDTH * IMG_HEIGHT
    overlay = Overlay('%s')
    sgms = [getattr(overlay, 'SGM_GreyCost_%%d' %% k) for k in range(SECTIONS)]
    remap_hls_0 = overlay.remap_hls_0
    remap_hls_1 = overlay.remap_hls_1
    inL_offs = sgms[0].register_map.inL.address
    inR_offs = sgms[0].register_map.inR.address
    outD_offs = sgms[0].register_map.outD.address
    CTRL = sgms[0].register_map.CTRL.address
    map_data_V = remap_hls_0.register_map.map_data_V.address
    pin_V = remap_hls_0.register_map.pin_V.address
    pout_V = remap_hls_0.register_map.pout_V.address
    OUT = '/home/xilinx/sgm_pynq_ver/output_images/'

    def point_sgms(base, left, right, out):
        for k, b in enumerate(sgms):
            b.write(inL_offs, base + left + k * ADDRESS_OFFSET)
            b.write(inR_offs, base + right + k * ADDRESS_OFFSET)
            b.write(outD_offs, base + out + k * ADDRESS_OFFSET)

    def wait_done(blocks):
        done = [False] * len(blocks)
        while not all(done):
            for k, b in enumerate(blocks):
                done[k] = done[k] or b.register_map.CTRL.AP_DONE
            time.sleep(0.0005)

    def save(name, buf, offset):
        img = np.zeros((IMG_HEIGHT, IMG_WIDTH), dtype=np.ubyte)
        img[:, :] = np.frombuffer(xlnk.cma_get_buffer(buf, offset + image_size), dtype=np.uint8)[offset:].reshape(
            IMG_HEIGHT, IMG_WIDTH)
        cv2.imwrite(OUT + name, img)
    """ % BIT)


def need_shared(test):
    if not os.path.exists(HWH):
        test.skipTest("shared reference folder absent: " + HWH)
    if cv2 is None:
        test.skipTest("python3-opencv not installed")


class Board(unittest.TestCase):
    """A board root like the authors' /home/xilinx (from ../shared/reference), a scratch folder."""

    def setUp(self):
        need_shared(self)
        self.tmp = tempfile.mkdtemp(prefix="svp-pynq-test-")
        self.root = os.path.join(self.tmp, "board")
        ver = os.path.join(self.root, "sgm_pynq_ver")
        for d in ("census_mgm_multi_bit", "elp_capture", "test_images"):
            os.makedirs(os.path.join(ver, d))
        open(os.path.join(ver, "census_mgm_multi_bit", "design_1.bit"), "wb").close()  # never read
        shutil.copyfile(HWH, os.path.join(ver, "census_mgm_multi_bit", "design_1.hwh"))
        for side in ("left", "right"):
            shutil.copyfile(os.path.join(REF, "board", "elp640_%s_rmap.bin" % side),
                            os.path.join(ver, "elp_capture", "elp640_%s_rmap.bin" % side))
        for f in ("teddy_left.ppm", "teddy_right.ppm"):
            shutil.copyfile(os.path.join(REF, "fpga", "inputs", f), os.path.join(ver, "test_images", f))
        self.images = os.path.join(ver, "test_images")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def run_script(self, body, *options, name="script.py", expect=0):
        """Runs the script with python3 -m stereo_vp.pynq; returns (stdout, stderr, out folder)."""
        path = os.path.join(self.tmp, name)
        with open(path, "w") as f:
            f.write(body)
        out = os.path.join(self.tmp, "out-" + name)
        cmd = [sys.executable, "-m", "stereo_vp.pynq", "--exe", EXE, "--board-root", self.root, "--out", out] + \
            list(options) + [path]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        if expect is not None:
            self.assertEqual(r.returncode, expect, "stdout:\n%s\nstderr:\n%s" % (r.stdout, r.stderr))
        return r.stdout, r.stderr, out

    def cli(self, *args):
        r = subprocess.run([EXE] + list(args), capture_output=True, text=True, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r.stdout

    def grey(self, path):
        img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
        self.assertIsNotNone(img, path)
        return img

    def match(self, left, right, *sets):
        out = os.path.join(self.tmp, "match-%d.png" % len(os.listdir(self.tmp)))
        args = ["match", "--profile", "board", "--left", left, "--right", right, "--out", out]
        for s in sets:
            args += ["--set", s]
        self.cli(*args)
        return self.grey(out)

    def assert_same(self, a, b, what):
        self.assertEqual(a.shape, b.shape, what)
        self.assertEqual(int(np.count_nonzero(a != b)), 0, what)


def trace_writes(path):
    """(address, value) of every register write of a register_trace.txt ("time W addr value")."""
    out = []
    with open(path) as f:
        for line in f:
            t, rw, addr, value = line.split()
            if rw == "W":
                out.append((int(addr, 16), int(value, 16)))
    return out


class TestFiveBlocks(Board):
    def test_five_blocks_driver_sections_equal_match_and_run(self):
        """Five SGM blocks on one image with the driver's section arithmetic, twice: the disparity equals
        `stereo-vp match --profile board`; the argument registers are those `run`'s firmware writes (relative
        to each one's buffer); two runs give identical stdout, files, register trace and report figures."""
        body = PRELUDE + textwrap.dedent("""\
            imagel = cv2.imread('/home/xilinx/sgm_pynq_ver/test_images/teddy_left.ppm', 0)
            imager = cv2.imread('/home/xilinx/sgm_pynq_ver/test_images/teddy_right.ppm', 0)
            xlnk = Xlnk()
            Image_buf = xlnk.cma_alloc(0x0A00000, data_type="unsigned char")
            phys = xlnk.cma_get_phy_addr(Image_buf)
            Image_buf[0:image_size] = imagel.flatten()[0:image_size]
            Image_buf[image_size:image_size * 2] = imager.flatten()[0:image_size]
            point_sgms(phys, 0, image_size, 12 * image_size)
            start_time = time.time()
            for b in reversed(sgms):
                b.write(CTRL, 0b00000001)
            wait_done(sgms)
            print("--- %s seconds ---" % (time.time() - start_time))
            print(xlnk.cma_stats())
            save('disp_im_buffer.png', Image_buf, 12 * image_size)
            xlnk.cma_free(Image_buf)
            """)
        runs = []
        for i in range(2):
            report = os.path.join(self.tmp, "report%d.json" % i)
            stdout, stderr, out = self.run_script(body, "--profile", "board", "--report", report, name="five%d.py" % i)
            disp = self.grey(os.path.join(out, "sgm_pynq_ver", "output_images", "disp_im_buffer.png"))
            with open(report) as f:
                rep = json.load(f)
            with open(os.path.splitext(report)[0] + "_register_trace.txt") as f:
                trace = f.read()
            runs.append((stdout, disp, rep, trace))
        stdout, disp, rep, trace = runs[0]
        want = self.match(os.path.join(self.images, "teddy_left.ppm"), os.path.join(self.images, "teddy_right.ppm"))
        self.assert_same(disp, want, "five-block PYNQ script vs stereo-vp match --profile board")
        self.assertRegex(stdout, r"--- 0\.0\d+ seconds ---")  # one frame of simulated time, ~97 ms
        self.assertIn("'Buffer Count': 1", stdout)
        self.assertEqual(rep["remote_port"]["sgm_frames"], 1)
        self.assertGreater(rep["fps"], 5)
        # deterministic: the same stdout, output, trace and report figures (wall-clock fields aside)
        self.assertEqual(runs[1][0], stdout)
        self.assert_same(runs[1][1], disp, "second run")
        self.assertEqual(runs[1][3], trace)
        for k in ("fps", "blocks", "ddr", "ports", "resources", "power_w", "remote_port"):
            self.assertEqual(runs[1][2][k], rep[k], k)
        # the firmware of `run` on the same .hwh and profile, one rectified frame
        hwh = os.path.join(self.root, "sgm_pynq_ver", "census_mgm_multi_bit", "design_1.hwh")
        fw = os.path.join(self.tmp, "fw")
        self.cli("run", "--quiet", "--platform", hwh, "--profile", "board", "--left",
                 os.path.join(self.images, "teddy_left.ppm"), "--right", os.path.join(self.images, "teddy_right.ppm"),
                 "--frames", "1", "--out", fw)

        def arguments(writes):
            regs = {}
            for addr, value in writes:
                k = (addr - 0x43C20000) >> 16
                if 0 <= k < 5 and addr & 0xFFFF in (0x10, 0x18, 0x20):
                    regs.setdefault((k, addr & 0xFFFF), value)
            base = regs[(0, 0x10)]
            return {key: v - base for key, v in regs.items()}, base

        script_args, script_base = arguments(trace_writes(os.path.splitext(
            os.path.join(self.tmp, "report0.json"))[0] + "_register_trace.txt"))
        fw_args, fw_base = arguments(trace_writes(os.path.join(fw, "register_trace.txt")))
        self.assertEqual(len(script_args), 15)
        # each block's inL/outD at k * ADDRESS_OFFSET (94 * 640) from block 0's, in both
        for k in range(5):
            self.assertEqual(script_args[(k, 0x10)], k * 94 * 640)
            self.assertEqual(fw_args[(k, 0x10)] - fw_args[(0, 0x10)], k * 94 * 640)
            self.assertEqual(script_args[(k, 0x20)] - script_args[(0, 0x20)], fw_args[(k, 0x20)] - fw_args[(0, 0x20)])
        fw_disp = self.grey(os.path.join(fw, "disparity_0000.png"))
        self.assert_same(fw_disp, want, "run's firmware on the same .hwh")


class TestRemapSgm(Board):
    def test_remap_then_sgm_through_the_board_maps(self):
        """The remaps through the ELP .bin maps, then the SGM blocks on the rectified frames: the rectified
        buffers equal `stereo-vp remap --map X.bin`, the disparity `match --profile board` of them."""
        body = PRELUDE + textwrap.dedent("""\
            imagel = cv2.imread('/home/xilinx/sgm_pynq_ver/test_images/teddy_left.ppm', 0)
            imager = cv2.imread('/home/xilinx/sgm_pynq_ver/test_images/teddy_right.ppm', 0)
            left_rmap = np.fromfile("/home/xilinx/sgm_pynq_ver/elp_capture/elp640_left_rmap.bin", dtype=np.ubyte, count=-1, sep='')
            right_rmap = np.fromfile("/home/xilinx/sgm_pynq_ver/elp_capture/elp640_right_rmap.bin", dtype=np.ubyte, count=-1, sep='')
            xlnk = Xlnk()
            Image_buf = xlnk.cma_alloc(0x0A00000, data_type="unsigned char")
            phys = xlnk.cma_get_phy_addr(Image_buf)
            xlnk.cma_get_buffer(Image_buf, 10 * image_size)[0:10 * image_size] = np.concatenate(
                [imagel.flatten(), imager.flatten(), left_rmap, right_rmap]).tobytes()
            remap_hls_0.write(map_data_V, phys + 2 * image_size)
            remap_hls_1.write(map_data_V, phys + 6 * image_size)
            remap_hls_0.write(pin_V, phys + 0 * image_size)
            remap_hls_0.write(pout_V, phys + 10 * image_size)
            remap_hls_1.write(pin_V, phys + 1 * image_size)
            remap_hls_1.write(pout_V, phys + 11 * image_size)
            remap_hls_0.register_map.CTRL.AP_START = 1
            remap_hls_1.register_map.CTRL.AP_START = 1
            wait_done([remap_hls_0, remap_hls_1])
            point_sgms(phys, 10 * image_size, 11 * image_size, 12 * image_size)
            for b in sgms:
                b.register_map.CTRL.AP_START = 1
            wait_done(sgms)
            save('rec_iml_buffer.png', Image_buf, 10 * image_size)
            save('rec_imr_buffer.png', Image_buf, 11 * image_size)
            save('disp_im_buffer.png', Image_buf, 12 * image_size)
            """)
        stdout, stderr, out = self.run_script(body, "--profile", "board")
        res = os.path.join(out, "sgm_pynq_ver", "output_images")
        for side, tag in (("left", "iml"), ("right", "imr")):
            raw = os.path.join(self.tmp, "raw_%s.png" % side)
            cv2.imwrite(raw, cv2.imread(os.path.join(self.images, "teddy_%s.ppm" % side), 0))
            want = os.path.join(self.tmp, "rec_%s.png" % side)
            self.cli("remap", "--in", raw, "--map", os.path.join(REF, "board", "elp640_%s_rmap.bin" % side), "--out", want)
            self.assert_same(self.grey(os.path.join(res, "rec_%s_buffer.png" % tag)), self.grey(want), "rectified " + side)
        disp = self.grey(os.path.join(res, "disp_im_buffer.png"))
        self.assert_same(disp, self.match(os.path.join(self.tmp, "rec_left.png"), os.path.join(self.tmp, "rec_right.png")),
                         "disparity of the rectified pair")
        self.assertNotIn("hazard", stderr.lower())


class TestStartedTogether(Board):
    def test_remap_and_sgm_started_together_report_the_hazard(self):
        """The remaps and the SGM blocks started together on one rectified buffer (as the authors'
        mgm_overlay_multi.py does): the blocks read rows the remaps write later or while they run; every
        such read-after-write hazard is in the report (reader, writer, rows) and one warning line per block."""
        body = PRELUDE + textwrap.dedent("""\
            imagel = cv2.imread('/home/xilinx/sgm_pynq_ver/test_images/teddy_left.ppm', 0)
            imager = cv2.imread('/home/xilinx/sgm_pynq_ver/test_images/teddy_right.ppm', 0)
            left_rmap = np.fromfile("/home/xilinx/sgm_pynq_ver/elp_capture/elp640_left_rmap.bin", dtype=np.ubyte)
            right_rmap = np.fromfile("/home/xilinx/sgm_pynq_ver/elp_capture/elp640_right_rmap.bin", dtype=np.ubyte)
            xlnk = Xlnk()
            Image_buf = xlnk.cma_alloc(0x0A00000, data_type="unsigned char")
            phys = xlnk.cma_get_phy_addr(Image_buf)
            xlnk.cma_get_buffer(Image_buf, 10 * image_size)[0:10 * image_size] = np.concatenate(
                [imagel.flatten(), imager.flatten(), left_rmap, right_rmap]).tobytes()
            for k, r in enumerate([remap_hls_0, remap_hls_1]):
                r.write(map_data_V, phys + (2 + 4 * k) * image_size)
                r.write(pin_V, phys + k * image_size)
                r.write(pout_V, phys + (10 + k) * image_size)
            point_sgms(phys, 10 * image_size, 11 * image_size, 12 * image_size)
            remap_hls_0.write(CTRL, 1)
            remap_hls_1.write(CTRL, 1)
            for b in reversed(sgms):
                b.write(CTRL, 1)
            wait_done(sgms)
            """)
        report = os.path.join(self.tmp, "report.json")
        stdout, stderr, out = self.run_script(body, "--profile", "board", "--report", report)
        with open(report) as f:
            rep = json.load(f)
        hz = rep["hazards"]
        self.assertTrue(hz, "no hazard reported")
        readers = {h["reader"].split(".")[-1] for h in hz}
        writers = {h["writer"].split(".")[-1] for h in hz}
        self.assertTrue(readers <= {"SGM_GreyCost_%d" % k for k in range(5)}, readers)
        self.assertTrue(writers <= {"remap_hls_0", "remap_hls_1"}, writers)
        warned = [l for l in stderr.splitlines() if "hazard" in l.lower()]
        self.assertEqual(len(warned), len(readers), stderr)
        for r in readers:
            self.assertEqual(sum(r in l for l in warned), 1, r)


class TestCameraLoop(Board):
    def test_auto_restart_with_a_file_camera(self):
        """The authors' camera loop (mgm_overlay_multi.py's shape): auto-restart on every block, frames from
        cv2.VideoCapture(0/1) (--camera N=FILE) at the camera's rate in simulated time, a frame read back per
        iteration; the last disparity equals match of the same pair; fps counts completed SGM frames."""
        body = PRELUDE + textwrap.dedent("""\
            capl = cv2.VideoCapture(0)
            capr = cv2.VideoCapture(1)
            xlnk = Xlnk()
            Image_buf = xlnk.cma_alloc(0x0A00000, data_type="unsigned char")
            phys = xlnk.cma_get_phy_addr(Image_buf)
            view = np.frombuffer(xlnk.cma_get_buffer(Image_buf, 13 * image_size), dtype=np.uint8)
            ret, framel = capl.read()
            ret, framer = capr.read()
            view[0:image_size] = cv2.cvtColor(framel, cv2.COLOR_BGR2GRAY).flatten()
            view[image_size:2 * image_size] = cv2.cvtColor(framer, cv2.COLOR_BGR2GRAY).flatten()
            point_sgms(phys, 0, image_size, 12 * image_size)
            for b in reversed(sgms):
                b.write(CTRL, 0b10000001)
            start_time = time.time()
            count = 0
            while count < 8:
                ret, framel = capl.read()
                ret, framer = capr.read()
                view[0:image_size] = cv2.cvtColor(framel, cv2.COLOR_BGR2GRAY).flatten()
                view[image_size:2 * image_size] = cv2.cvtColor(framer, cv2.COLOR_BGR2GRAY).flatten()
                count = count + 1
                print(count, "%.4f" % (time.time() - start_time))
            for b in sgms:
                b.write(CTRL, 0b00000000)  # auto-restart off: the run in progress completes
            while not all(b.register_map.CTRL.AP_IDLE for b in sgms):
                time.sleep(0.001)
            save('disp_im_buffer.png', Image_buf, 12 * image_size)
            capl.release()
            capr.release()
            """)
        report = os.path.join(self.tmp, "report.json")
        stdout, stderr, out = self.run_script(body, "--profile", "board", "--report", report, "--camera",
                                              "0=" + os.path.join(self.images, "teddy_left.ppm"), "--camera",
                                              "1=" + os.path.join(self.images, "teddy_right.ppm"))
        times = [float(l.split()[1]) for l in stdout.splitlines() if re.match(r"^\d ", l)]
        self.assertEqual(len(times), 8)
        # frames arrive at camera.fps = 30 in simulated time: one every 33.3 ms
        for a, b in zip(times, times[1:]):
            self.assertAlmostEqual(b - a, 1 / 30, places=3)
        with open(report) as f:
            rep = json.load(f)
        # 8 camera frames (267 ms) and the run in progress: two or three SGM frames of ~97 ms
        self.assertIn(rep["remote_port"]["sgm_frames"], (2, 3))
        self.assertGreater(rep["fps"], 1)
        disp = self.grey(os.path.join(out, "sgm_pynq_ver", "output_images", "disp_im_buffer.png"))
        self.assert_same(disp, self.match(os.path.join(self.images, "teddy_left.ppm"),
                                          os.path.join(self.images, "teddy_right.ppm")), "auto-restart loop")


class TestAllocate(Board):
    def test_allocate_buffers_and_mmio(self):
        """pynq.allocate (PYNQ 2.5's PynqBuffer) for inputs and output, MMIO on an IP and on DDR."""
        body = textwrap.dedent("""\
            import numpy as np, cv2
            from pynq import Overlay, allocate, MMIO
            overlay = Overlay('%s')
            print(list(overlay.ip_dict)[:3], hex(overlay.ip_dict['SGM_GreyCost_0']['phys_addr']),
                  overlay.ip_dict['SGM_GreyCost_0']['addr_range'], overlay.ip_dict['SGM_GreyCost_0']['type'])
            left = cv2.imread('/home/xilinx/sgm_pynq_ver/test_images/teddy_left.ppm', 0)
            right = cv2.imread('/home/xilinx/sgm_pynq_ver/test_images/teddy_right.ppm', 0)
            l = allocate(shape=(480, 640), dtype=np.uint8)
            r = allocate(shape=(480, 640), dtype=np.uint8)
            d = allocate(shape=(480, 640), dtype=np.uint8)
            l[:] = left
            r[:] = right
            l.flush(); r.flush()
            sgm = MMIO(overlay.ip_dict['SGM_GreyCost_0']['phys_addr'], 0x10000)
            sgm.write(0x10, l.physical_address)
            sgm.write(0x18, r.device_address)
            sgm.write(0x20, d.physical_address)
            sgm.write(0x00, 1)
            polls = 0
            while not (sgm.read(0x00) & 2):
                polls += 1
            d.invalidate()
            ddr = MMIO(d.physical_address, 16)
            print("polls", polls > 1000, "ddr word", ddr.read(4) == int(np.frombuffer(d.tobytes()[4:8], '<u4')[0]))
            cv2.imwrite('/home/xilinx/d.png', np.array(d))
            """ % BIT)
        stdout, stderr, out = self.run_script(body, "--profile", "board")
        self.assertIn("['remap_hls_0', 'remap_hls_1', 'SGM_GreyCost_0'] 0x43c20000 65536 xilinx.com:hls:SGM_GreyCost:1.0",
                      stdout)
        self.assertIn("polls True ddr word True", stdout)
        # SGM_GreyCost_0 alone computes its section of the driver's geometry
        got = self.grey(os.path.join(out, "d.png"))
        rows = np.nonzero(got.any(axis=1))[0]
        self.assertGreater(len(rows), 90)
        lo, hi = rows[0], rows[-1] + 1
        sect = self.match(os.path.join(self.images, "teddy_left.ppm"), os.path.join(self.images, "teddy_right.ppm"))
        self.assert_same(got[lo:hi], sect[lo:hi], "block 0's rows")
        self.assertEqual(int(np.count_nonzero(got[hi:])), 0)


class TestInertIp(Board):
    def test_ips_without_a_model_are_inert_register_blocks(self):
        """A platform with three SGM blocks under the five-block .hwh: SGM_GreyCost_3/4 have no model, become
        inert ap_ctrl_hs register blocks (ap_idle, writes held) and are named in one warning."""
        body = textwrap.dedent("""\
            from pynq import Overlay
            ov = Overlay('%s')
            s4 = ov.SGM_GreyCost_4
            s4.write(0x10, 0x1234)
            print(hex(s4.read(0x10)), s4.register_map.CTRL.AP_IDLE, s4.register_map.CTRL.AP_DONE)
            s4.register_map.CTRL.AP_START = 1
            print(s4.register_map.CTRL.AP_START, s4.register_map.CTRL.AP_DONE)
            """ % BIT)
        stdout, stderr, out = self.run_script(body, "--set", "sgm.blocks=3")
        self.assertEqual(stdout, "0x1234 1 0\n1 0\n")
        warned = [l for l in stderr.splitlines() if "no model of" in l]
        self.assertEqual(len(warned), 1, stderr)
        self.assertIn("no model of SGM_GreyCost_3, SGM_GreyCost_4 (xilinx.com:hls:SGM_GreyCost:1.0)", warned[0])


class TestRefusals(Board):
    def check(self, body, want, *options):
        stdout, stderr, out = self.run_script(PRELUDE + textwrap.dedent(body), *options, expect=1)
        last = [l for l in stderr.splitlines() if l.strip()][-1]
        self.assertIn(want, last, stderr)
        return stderr

    def test_unknown_ip(self):
        self.check("overlay.SGM_GreyCost_9.write(0, 1)\n",
                   "AttributeError: Could not find IP or hierarchy SGM_GreyCost_9 in overlay")

    def test_bad_offset(self):
        self.check("sgms[0].read(0x10000)\n", "IndexError: index 16384 is out of bounds for axis 0 with size 16384")

    def test_float_write(self):
        self.check("sgms[0].write(0x10, 1.5)\n", "ValueError: Data type must be int or bytes.")

    def test_buffer_outside_ddr(self):
        stderr = self.check("""\
            point_sgms(0x20000000, 0, 0, 0)
            sgms[0].write(CTRL, 1)
            wait_done([sgms[0]])
            """, "the platform stopped: simulation stopped: soc.SGM_GreyCost_0: read of")
        self.assertIn("0x20000000", stderr)

    def test_missing_bitstream(self):
        stdout, stderr, out = self.run_script("from pynq import Overlay\nOverlay('/home/xilinx/nothing.bit')\n", expect=1)
        self.assertIn("OSError: Bitstream file /home/xilinx/nothing.bit does not exist.", stderr)

    def test_clear_on_read_wait_is_found(self):
        """Waiting for both remaps with `and` consumes one's ap_done (clear-on-read) and waits for ever, on the
        board too; the platform sees that nothing can change the polled register and says so in one line."""
        stdout, stderr, out = self.run_script(PRELUDE + textwrap.dedent("""\
            for k, r in enumerate([remap_hls_0, remap_hls_1]):  # (zero maps and frames of their own)
                r.write(map_data_V, 0x18000000 + k * 0x200000)
                r.write(pin_V, 0x18500000 + k * 0x80000)
                r.write(pout_V, 0x18600000 + k * 0x80000)
            remap_hls_0.register_map.CTRL.AP_START = 1
            remap_hls_1.register_map.CTRL.AP_START = 1
            while not (remap_hls_0.register_map.CTRL.AP_DONE and remap_hls_1.register_map.CTRL.AP_DONE):
                pass
            """), expect=1)
        lines = [l for l in stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, stderr)
        self.assertRegex(lines[0], r"waits for ever: reading remap_hls_0 CTRL \(0x43c00000\) returns 0x00000004 "
                                   r"unchanged \(\d+ reads over [\d.]+ ms\) while no IP runs")

    def test_waiting_for_ever_ends_in_one_line(self):
        stdout, stderr, out = self.run_script(PRELUDE + "sgms[3].register_map.CTRL.AP_IDLE\nwhile True:\n"
                                              "    time.sleep(0.01)\n", "--max-sim-s", "0.3", expect=1)
        lines = [l for l in stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, stderr)
        self.assertRegex(lines[0], r"ran past --max-sim-s 0\.3 s of simulated time while sleeping 0\.01 s; its last "
                                   r"register access: reading SGM_GreyCost_3 CTRL \(0x43c50000\)$")


if __name__ == "__main__":
    unittest.main()
