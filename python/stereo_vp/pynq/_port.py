"""The remote CPU port's client: this Python process is the Zynq PS's CPU.

The SoC runs in a child process (`stereo-vp run --remote-port MAILBOX --ddr-file DDR`,
models/cpu/remote_port.h). Requests go through a 4 KiB shared mailbox, one at a time: the
simulation advances only while it executes one, so it is always at this program's time.
The DDR's 512 MiB are a shared file this process maps too: physical address = offset.

The mailbox layout below mirrors models/cpu/remote_port.h (tests/pynq checks they agree).
"""

import ctypes
import errno
import json
import mmap
import os
import struct
import subprocess
import tempfile
import time as _time

MAGIC = 0x50505653  # "SVPP"
VERSION = 1
MAILBOX_BYTES = 4096
OFF_MAGIC, OFF_VERSION, OFF_REQ_SEQ, OFF_REP_SEQ = 0, 4, 8, 12
OFF_SERVER_WAITING, OFF_CLIENT_WAITING, OFF_STATE = 16, 20, 24
OFF_OP, OFF_A0, OFF_A1, OFF_A2 = 32, 40, 48, 56
OFF_STATUS, OFF_R0, OFF_TIME_PS, OFF_TEXT = 64, 72, 80, 88
STATE_STARTING, STATE_SERVING, STATE_FINISHED = 0, 1, 2
OP_READ32, OP_WRITE32, OP_SLEEP, OP_TIME, OP_IRQ_ENABLE, OP_WAIT_IRQ, OP_QUIT = 1, 2, 3, 4, 5, 6, 7
ST_OK, ST_AXI_ERROR, ST_TIME_LIMIT, ST_BAD_REQUEST, ST_STALLED = 0, 1, 2, 3, 4
DDR_BYTES = 512 << 20

_SYS_FUTEX = 202  # x86-64 (the only kind of machine this project runs on)
_FUTEX_WAIT, _FUTEX_WAKE = 0, 1


class PlatformError(RuntimeError):
    """The platform (the simulator child) refused or failed: its one-line message."""


class AxiError(RuntimeError):
    """A register access got an AXI error response (no IP at that address, ...)."""


class TimeLimit(RuntimeError):
    """The program ran past --max-sim-s of simulated time; the message names what it waited for."""


class Stalled(TimeLimit):
    """The program polls a register that cannot change (the same value, over and over, while no IP runs)."""


class _Timespec(ctypes.Structure):
    _fields_ = [("tv_sec", ctypes.c_long), ("tv_nsec", ctypes.c_long)]


class Port:
    """One platform child and its mailbox. Not thread-safe (a CPU runs one access at a time)."""

    def __init__(self, exe, args, stderr=None):
        self._dir = tempfile.mkdtemp(prefix="svp-port-", dir="/dev/shm" if os.path.isdir("/dev/shm") else None)
        self.mailbox_path = os.path.join(self._dir, "mailbox")
        self.ddr_path = os.path.join(self._dir, "ddr")
        with open(self.mailbox_path, "wb") as f:
            f.write(struct.pack("<II", MAGIC, VERSION) + bytes(MAILBOX_BYTES - 8))
        with open(self.ddr_path, "wb") as f:
            f.truncate(DDR_BYTES)  # sparse: only touched pages take memory
        self._mfd = os.open(self.mailbox_path, os.O_RDWR)
        self._mb = mmap.mmap(self._mfd, MAILBOX_BYTES)
        self._dfd = os.open(self.ddr_path, os.O_RDWR)
        self.ddr = mmap.mmap(self._dfd, DDR_BYTES)
        self._words = memoryview(self._mb).cast("I")
        self._req = struct.Struct("<IIQQQ")
        self._rep = struct.Struct("<iIQQ")
        self._seq = 0
        self._libc = ctypes.CDLL(None, use_errno=True)
        self._libc.syscall.restype = ctypes.c_long
        base = ctypes.addressof(ctypes.c_char.from_buffer(self._mb))
        self._rep_addr = ctypes.c_void_p(base + OFF_REP_SEQ)
        self._req_addr = ctypes.c_void_p(base + OFF_REQ_SEQ)
        self._tmo = _Timespec(0, 20_000_000)
        self.requests = 0
        self.last_access = None  # (write?, address) of the last register access
        self.time_ps = 0
        self.closed = False
        self.error_line = None  # the child's own error line, once it failed (not echoed twice)
        self._stderr_file = tempfile.TemporaryFile() if stderr is None else None
        cmd = [exe, "run", "--remote-port", self.mailbox_path, "--ddr-file", self.ddr_path] + list(args)
        self.proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                     stderr=self._stderr_file if stderr is None else stderr)
        # the child elaborates the SoC, then serves
        while self._words[OFF_STATE // 4] == STATE_STARTING:
            if self.proc.poll() is not None:
                self._unlink()
                self._fail_child("the platform did not start")
            self._libc.syscall(_SYS_FUTEX, self._rep_addr, _FUTEX_WAIT, 0, ctypes.byref(self._tmo), None, 0)
        self.info = self._text()
        self.time_ps = struct.unpack_from("<Q", self._mb, OFF_TIME_PS)[0]
        self._unlink()  # both sides have them mapped: nothing is left behind, however either ends

    # -- errors ------------------------------------------------------------------------------
    def child_stderr(self):
        if self._stderr_file is None:
            return ""
        self._stderr_file.seek(0)
        return self._stderr_file.read().decode("utf-8", "replace")

    def _fail_child(self, what):
        """Raises PlatformError with the child's last stderr line (its one-line error), or `what`."""
        if self.proc.returncode is None:
            self.proc.communicate()
        lines = [l for l in self.child_stderr().splitlines() if l.strip()]
        why = lines[-1] if lines else "%s (exit status %d)" % (what, self.proc.returncode)
        if why.startswith("stereo-vp: error: "):
            why = why[len("stereo-vp: error: "):]
        self.closed = True
        self.error_line = lines[-1] if lines else None
        raise PlatformError(why)

    def _text(self):
        raw = bytes(self._mb[OFF_TEXT:MAILBOX_BYTES])
        return raw.split(b"\0", 1)[0].decode("utf-8", "replace")

    # -- one request -------------------------------------------------------------------------
    def call(self, op, a0=0, a1=0, a2=0):
        if self.closed:
            raise PlatformError("the platform has stopped")
        seq = (self._seq + 1) & 0xFFFFFFFF
        self._seq = seq
        self._req.pack_into(self._mb, OFF_OP, op, 0, a0, a1, a2)
        words = self._words
        words[OFF_REQ_SEQ // 4] = seq
        if words[OFF_SERVER_WAITING // 4]:
            self._libc.syscall(_SYS_FUTEX, self._req_addr, _FUTEX_WAKE, 1, None, None, 0)
        rep = OFF_REP_SEQ // 4
        spins = 0
        while words[rep] != seq:
            spins += 1
            if spins > 64:  # the simulation is busy: keep looking, yielding the core
                os.sched_yield()
            if spins > 1064:  # ~1 ms: sleep until it answers
                words[OFF_CLIENT_WAITING // 4] = 1
                while words[rep] != seq:
                    self._libc.syscall(_SYS_FUTEX, self._rep_addr, _FUTEX_WAIT, words[rep],
                                       ctypes.byref(self._tmo), None, 0)
                    if words[rep] != seq and self.proc.poll() is not None:
                        words[OFF_CLIENT_WAITING // 4] = 0
                        self._fail_child("the platform stopped")
                words[OFF_CLIENT_WAITING // 4] = 0
        status, _, r0, self.time_ps = self._rep.unpack_from(self._mb, OFF_STATUS)
        self.requests += 1
        if status != ST_OK:
            text = self._text()
            if status == ST_AXI_ERROR:
                raise AxiError(text)
            if status == ST_TIME_LIMIT:
                raise TimeLimit(text)
            if status == ST_STALLED:
                raise Stalled(text)
            raise PlatformError(text)
        return r0

    def read32(self, addr):
        self.last_access = (False, addr)
        return self.call(OP_READ32, addr)

    def write32(self, addr, value):
        self.last_access = (True, addr)
        self.call(OP_WRITE32, addr, value)

    def sleep_ps(self, ps):
        self.call(OP_SLEEP, ps)

    def now_ps(self):
        return self.time_ps

    def irq_enable(self, irq_id):
        self.call(OP_IRQ_ENABLE, irq_id)

    def wait_irq(self, timeout_ps=0):
        return bool(self.call(OP_WAIT_IRQ, timeout_ps))

    def quit(self, status=0):
        """Ends the program's run; returns the child's stdout (its --json report) once it has finished."""
        if self.closed:
            return None
        try:
            self.call(OP_QUIT, status & 0xFFFFFFFF)
        finally:
            self.closed = True
        out, _ = self.proc.communicate()
        if self.proc.returncode != 0:
            self._fail_child("the platform failed")
        return out.decode("utf-8", "replace")

    def close(self):
        """Stops the child if it still runs and removes the shared files."""
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.closed = True
        try:
            self._words.release()
            self._mb.close()
            self.ddr.close()
        except (BufferError, ValueError):
            pass  # a view into the DDR is still alive: the mapping goes with the process
        for fd in (self._mfd, self._dfd):
            try:
                os.close(fd)
            except OSError:
                pass
        if self._stderr_file is not None:
            self._stderr_file.close()
        self._unlink()

    def _unlink(self):
        for f in (self.mailbox_path, self.ddr_path):
            try:
                os.unlink(f)
            except OSError:
                pass
        try:
            os.rmdir(self._dir)
        except OSError:
            pass
